import { cubicBezier } from './cubicBezier.js';

/**
 * CSS <easing-function>s (CSS Easing Level 2), evaluated as the spec defines them, so that a CSS
 * export plays what the preview shows: linear, ease, ease-in, ease-out, ease-in-out,
 * cubic-bezier(x1, y1, x2, y2), steps(n[, position]) and linear(stops…).
 *
 * @typedef {{ text: string, at: (x: number) => number, slope: (x: number) => number, leaves: boolean }} Easing
 *   text: the easing in a canonical form (lower case, ASCII, numbers as JavaScript writes them,
 *   ", " between arguments: what files, links and CSS exports carry); at: output progress at
 *   input progress x; slope: its derivative (0 on a step's flat; finite everywhere); leaves:
 *   whether its output may leave [0, 1] for an input within it (a Bézier's y handles or a
 *   linear() stop outside it; steps() never do)
 */

/** The named easings and what they stand for. */
export const NAMED_EASINGS = Object.freeze({
  linear: 'linear(0, 1)',
  ease: 'cubic-bezier(0.25, 0.1, 0.25, 1)',
  'ease-in': 'cubic-bezier(0.42, 0, 1, 1)',
  'ease-out': 'cubic-bezier(0, 0, 0.58, 1)',
  'ease-in-out': 'cubic-bezier(0.42, 0, 0.58, 1)',
  'step-start': 'steps(1, jump-start)',
  'step-end': 'steps(1, jump-end)',
});

/** A CSS <number>: no hex, no "Infinity", an optional exponent. */
const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

/** steps()' positions, and how many jumps each makes out of n steps. */
const STEP_POSITIONS = Object.freeze({
  'jump-start': 0,
  'jump-end': 0,
  'jump-none': -1,
  'jump-both': 1,
  start: 0,
  end: 0,
});

/**
 * Reads an easing.
 * @param {unknown} value a CSS <easing-function> string
 * @returns {Easing}
 * @throws {TypeError | RangeError} naming what is wrong: "easing: cubic-bezier x1 must be in [0, 1], got 2"
 */
export function parseEasing(value) {
  if (typeof value !== 'string') throw new TypeError(`easing must be a CSS easing function, got ${String(value)}`);
  const text = value.trim();
  const name = text.toLowerCase();
  if (name in NAMED_EASINGS)
    return { ...parseEasing(NAMED_EASINGS[/** @type {keyof typeof NAMED_EASINGS} */ (name)]), text: name };
  const call = /^([a-z-]+)\(([^()]*)\)$/.exec(name);
  if (!call) throw new TypeError(`easing: not an easing function: "${text}"`);
  const args = call[2].split(',').map((a) => a.trim());
  // Written again from what was read: whatever spaces or case came in, the text is plain ASCII.
  const canonical = `${call[1]}(${args.map((a) => a.split(/\s+/).filter(Boolean).map(token).join(' ')).join(', ')})`;
  if (call[1] === 'cubic-bezier') return { ...bezier(args), text: canonical };
  if (call[1] === 'steps') return { ...steps(args), text: canonical };
  if (call[1] === 'linear') return { ...linearStops(args), text: canonical };
  throw new TypeError(
    `easing: unknown function ${call[1]}(), use linear, ease, ease-in, ease-out, ease-in-out, cubic-bezier(), steps() or linear()`,
  );
}

/**
 * One token of an argument as it will be written: a number as JavaScript writes it ('.50' → '0.5',
 * '1e1' → '10'), a percentage likewise, a keyword as it is. Only called on text that parsed.
 * @param {string} t
 */
function token(t) {
  const pct = t.endsWith('%');
  const body = pct ? t.slice(0, -1) : t;
  return NUMBER.test(body) ? `${Number(body)}${pct ? '%' : ''}` : t;
}

/** @param {string[]} args */
function bezier(args) {
  if (args.length !== 4) throw new TypeError(`easing: cubic-bezier takes 4 numbers, got ${args.length}`);
  const [x1, y1, x2, y2] = args.map((a, i) => number(a, `cubic-bezier ${['x1', 'y1', 'x2', 'y2'][i]}`));
  for (const [name, x] of /** @type {[string, number][]} */ ([
    ['x1', x1],
    ['x2', x2],
  ])) {
    if (x < 0 || x > 1) throw new RangeError(`easing: cubic-bezier ${name} must be in [0, 1], got ${x}`);
  }
  return { ...cubicBezier(x1, y1, x2, y2), leaves: [y1, y2].some((y) => y < 0 || y > 1) };
}

/**
 * steps(n, position), per the spec: the current step is ⌊x·n⌋ (+1 for jump-start and jump-both),
 * clamped to [0, jumps], over jumps = n, n − 1 (jump-none) or n + 1 (jump-both).
 * @param {string[]} args
 */
function steps(args) {
  if (args.length < 1 || args.length > 2)
    throw new TypeError(`easing: steps takes a count and a position, got ${args.length} values`);
  const n = number(args[0], 'steps count');
  const position = args[1] ?? 'end';
  if (!(position in STEP_POSITIONS)) {
    throw new TypeError(`easing: steps position must be one of ${Object.keys(STEP_POSITIONS).join(', ')}, got ${position}`);
  }
  const none = position === 'jump-none';
  if (!Number.isInteger(n) || n < (none ? 2 : 1)) {
    throw new RangeError(
      `easing: steps count must be a whole number ≥ ${none ? 2 : 1}${none ? ' with jump-none' : ''}, got ${n}`,
    );
  }
  const jumps = n + STEP_POSITIONS[/** @type {keyof typeof STEP_POSITIONS} */ (position)];
  const early = position === 'jump-start' || position === 'start' || position === 'jump-both';
  return {
    at(/** @type {number} */ x) {
      let step = Math.floor(x * n) + (early ? 1 : 0);
      if (x >= 0 && step < 0) step = 0;
      if (x <= 1 && step > jumps) step = jumps;
      return step / jumps;
    },
    slope: () => 0,
    leaves: false,
  };
}

/**
 * linear(stops…): each stop an output and up to two input percentages. Canonicalized as the spec
 * says: the first input defaults to 0, the last to 1, an input below an earlier one is raised to
 * it, and runs without inputs are spread evenly between their neighbours. Evaluated piecewise
 * linearly, extended past the ends along the first and last pieces.
 * @param {string[]} args
 */
function linearStops(args) {
  /** @type {{ y: number, x: number | null }[]} */
  const points = [];
  args.forEach((arg, i) => {
    const parts = arg.split(/\s+/).filter(Boolean);
    const nums = parts.filter((p) => !p.endsWith('%'));
    const pcts = parts.filter((p) => p.endsWith('%'));
    if (nums.length !== 1 || pcts.length > 2)
      throw new TypeError(`easing: linear() stop ${i + 1} must be a number with up to two percentages, got "${arg}"`);
    const y = number(nums[0], `linear() stop ${i + 1}`);
    if (pcts.length === 0) points.push({ y, x: null });
    for (const p of pcts) points.push({ y, x: number(p.slice(0, -1), `linear() stop ${i + 1} input`) / 100 });
  });
  if (args.length < 2) throw new RangeError(`easing: linear() needs at least 2 stops, got ${args.length}`);
  const xs = canonicalInputs(points.map((p) => p.x));
  const ys = points.map((p) => p.y);
  /** The last piece [i, i+1] with xs[i] ≤ x (the first one before the start). @param {number} x */
  const pieceAt = (x) => {
    let i = 0;
    for (let k = 0; k < xs.length; k++) if (xs[k] <= x) i = k;
    return Math.min(i, xs.length - 2);
  };
  return {
    leaves: ys.some((y) => y < 0 || y > 1),
    at(/** @type {number} */ x) {
      const i = pieceAt(x);
      const span = xs[i + 1] - xs[i];
      if (span === 0) return ys[i + 1];
      return ys[i] + ((x - xs[i]) / span) * (ys[i + 1] - ys[i]);
    },
    slope(/** @type {number} */ x) {
      const i = pieceAt(x);
      const span = xs[i + 1] - xs[i];
      return span === 0 ? 0 : (ys[i + 1] - ys[i]) / span;
    },
  };
}

/** @param {(number | null)[]} given @returns {number[]} */
function canonicalInputs(given) {
  const xs = [...given];
  if (xs[0] === null) xs[0] = 0;
  if (xs[xs.length - 1] === null) xs[xs.length - 1] = 1;
  let largest = -Infinity;
  for (let i = 0; i < xs.length; i++) {
    const x = xs[i];
    if (x === null) continue;
    if (x < largest) xs[i] = largest;
    largest = Math.max(largest, /** @type {number} */ (xs[i]));
  }
  for (let i = 1; i < xs.length; i++) {
    if (xs[i] !== null) continue;
    let j = i;
    while (xs[j] === null) j++;
    const a = /** @type {number} */ (xs[i - 1]);
    const b = /** @type {number} */ (xs[j]);
    for (let k = i; k < j; k++) xs[k] = a + ((b - a) * (k - i + 1)) / (j - i + 1);
    i = j;
  }
  return /** @type {number[]} */ (xs);
}

/** @param {string} text @param {string} name */
function number(text, name) {
  const v = NUMBER.test(text) ? Number(text) : NaN;
  if (!Number.isFinite(v)) throw new TypeError(`easing: ${name} must be a finite number, got ${text === '' ? 'nothing' : text}`);
  return v;
}

/**
 * The control points of an easing that is a cubic Bézier (a named one included; linear is the
 * straight cubic-bezier(0, 0, 1, 1)), or null for steps() and linear() with stops.
 * @param {string} easing @returns {number[] | null}
 */
export function bezierOf(easing) {
  const name = easing.trim().toLowerCase();
  if (name === 'linear') return [0, 0, 1, 1];
  const text = name in NAMED_EASINGS ? NAMED_EASINGS[/** @type {keyof typeof NAMED_EASINGS} */ (name)] : name;
  const m = /^cubic-bezier\(([^()]*)\)$/.exec(text);
  if (!m) return null;
  const v = m[1].split(',').map(Number);
  return v.length === 4 && v.every(Number.isFinite) ? v : null;
}
