// @vitest-environment jsdom
import { describe, expect, it } from 'vitest';
import { CAR_SETTINGS, createCar, validateCarSettings } from '../../src/car/carState.js';
import { CURVE_OPTIONS, KNOT_OPTIONS, resolveOptions } from '../../src/spline/index.js';
import { DEFAULT_VIEW, deserialize, makeDoc, serialize, validateDoc, validateView } from '../../src/state/document.js';
import { decodeShare, encodeShare } from '../../src/state/share.js';
import { createStore } from '../../src/state/store.js';
import { DEFAULT_TIMING, TIMING_SETTING, TIMING_SETTINGS } from '../../src/state/timingSettings.js';
import { VIEW_OPTIONS } from '../../src/state/viewOptions.js';
import { createTimingPanel } from '../../src/ui/timingPanel.js';
import { createCarPanel } from '../../src/ui/carPanel.js';
import { MESSAGES, translator } from '../../src/ui/i18n.js';
import { createPanel } from '../../src/ui/panel.js';

// Each option table is the one place an option is described: these tests walk every row and
// prove that validation, storage, the share link and the panel all follow it, so that a new
// row cannot be forgotten by any of them.

const points = [
  { x: 10, y: 20 },
  { x: 200, y: 40 },
  { x: 120, y: 300 },
  { x: 400, y: 220 },
];
const noop = () => {};
const handlers = /** @type {any} */ ({
  setOption: noop,
  setPointOption: noop,
  setView: noop,
  undo: noop,
  redo: noop,
  clear: noop,
  loadExample: noop,
  exportAs: noop,
  importFile: noop,
  sketchTolerance: () => 1,
  setSketchTolerance: noop,
});

/** A value the row accepts that is not its default (the default when there is no other). */
function other(row) {
  if (row.type === 'boolean') return !row.default;
  if (row.values) return row.values.find((v) => v !== row.default) ?? row.default;
  const { min, max } = row.limit;
  return row.type === 'integer' ? Math.round((min + max) / 3) : min + (max - min) / 4;
}

/** Values the row refuses, each in a different way. */
function bad(row) {
  if (row.type === 'boolean') return ['yes', 1];
  if (row.type === 'enum') return ['no-such-value', 3];
  if (row.values) return ['abc', (row.values[0] + row.values[1]) / 3, row.values[row.values.length - 1] + 1];
  const outside = [row.limit.max + 1, 'abc'];
  if (row.type === 'integer') outside.push(row.limit.min + 0.5);
  return outside;
}

describe('the curve option table', () => {
  it.each(CURVE_OPTIONS.map((r) => [r.key, r]))('%s: refused with its name, saved, restored, shared', (key, row) => {
    for (const value of bad(row)) {
      expect(() => validateDoc({ points, [key]: value }), `${key} = ${value}`).toThrow(key);
    }
    expect(() => resolveOptions({ [key]: 'no-such-value' })).toThrow(key);
    const value = other(row);
    const doc = makeDoc(points, { [key]: value });
    expect(doc[key]).toBe(value);
    const saved = JSON.parse(JSON.stringify(serialize(doc, DEFAULT_VIEW)));
    expect(saved[key]).toBe(value);
    expect(deserialize(saved).doc[key]).toBe(value);
    expect(decodeShare(encodeShare(doc))?.[key]).toBe(value);
    expect(makeDoc(points)[key]).toBe(row.default);
  });

  it.each(KNOT_OPTIONS.map((r) => [r.key, r]))('%s per point: refused with its place, saved, restored, shared', (key, row) => {
    expect(() => validateDoc({ points: [points[0], { ...points[1], [key]: row.limit.max + 1 }] })).toThrow(`points[1].${key}`);
    const own = points.map((p, i) => (i === 2 ? { ...p, [key]: row.limit.max } : p));
    const doc = makeDoc(own);
    expect(doc.points[2][key]).toBe(row.limit.max);
    expect(doc.points[1]).not.toHaveProperty(key);
    expect(deserialize(JSON.parse(JSON.stringify(serialize(doc, DEFAULT_VIEW)))).doc).toEqual(doc);
    expect(decodeShare(encodeShare(doc))).toEqual(doc);
    const store = createStore({ doc });
    store.actions.setPointOption(0, key, row.limit.min);
    expect(store.getState().doc.points[0][key]).toBe(row.limit.min);
    expect(() => store.actions.setPointOption(0, key, 'abc')).toThrow(`points[0].${key}`);
    expect(() => store.actions.setPointOption(0, 'grain', 3)).toThrow('grain is not a per-point setting');
    store.actions.undo();
    expect(store.getState().doc).toBe(doc);
  });

  it('has a control in the panel for every row, in its section, in its order, with its words in both languages', () => {
    const t = translator('en');
    const panel = createPanel(t, handlers, String);
    for (const row of CURVE_OPTIONS) {
      const section = panel.sections[row.control.section];
      expect(section.querySelector(`[data-key="${row.key}"]`), row.key).not.toBeNull();
      for (const lang of ['en', 'zh']) {
        for (const key of [row.label, row.hint, row.help, ...(row.values ?? []).map((v) => `${row.key}.${v}`)]) {
          if (key) expect(MESSAGES[lang], `${lang} ${key}`).toHaveProperty([key]);
        }
        if (row.control.kind === 'select') {
          for (const v of row.values) expect(MESSAGES[lang], `${lang} ${row.key}.${v}`).toHaveProperty([`${row.key}.${v}`]);
        }
      }
    }
    for (const row of KNOT_OPTIONS) {
      expect(panel.sections[row.control.section].querySelector(`[data-knot="${row.key}"]`)).not.toBeNull();
    }
    const curve = [...panel.sections.curve.querySelectorAll('[data-key], [data-knot]')].map(
      (el) => el.getAttribute('data-key') ?? `own ${el.getAttribute('data-knot')}`,
    );
    const byOrder = [...CURVE_OPTIONS].sort((a, b) => a.control.order - b.control.order).map((r) => r.key);
    expect(curve.filter((k) => !k.startsWith('own'))).toEqual(byOrder);
    // The selected point's own values together, in the table's order, after the options they override.
    const own = KNOT_OPTIONS.map((r) => curve.indexOf(`own ${r.key}`));
    expect(own).toEqual(own.map((_, i) => own[0] + i));
    for (const r of KNOT_OPTIONS) expect(curve.indexOf(`own ${r.key}`)).toBeGreaterThan(curve.indexOf(r.key));
  });
});

describe('the view option table', () => {
  it('disables a setting that qualifies another while that one is off, and only then', () => {
    const gated = VIEW_OPTIONS.filter((r) => r.control.with);
    expect(gated.map((r) => r.key)).toEqual(['combScale', 'tickStep']);
    // One reason to disable a control at a time: the family gate writes only when the family
    // changes and would be undone by this one, so a row has one or the other.
    for (const row of gated) expect(row.families, row.key).toBeUndefined();
    const panel = createPanel(translator('en'), handlers, String);
    for (const row of gated) {
      const owner = VIEW_OPTIONS.find((r) => r.key === row.control.with);
      expect(owner?.type, row.key).toBe('boolean');
      const select = /** @type {HTMLSelectElement} */ (panel.sections.show.querySelector(`[data-key="${row.key}"]`));
      for (const on of [false, true, false]) {
        const state = { doc: makeDoc(points), view: { ...DEFAULT_VIEW, [owner.key]: on }, selected: -1, selection: [] };
        panel.update(/** @type {any} */ (state), false, false);
        expect(select.disabled, `${row.key} with ${owner.key} ${on}`).toBe(!on);
      }
    }
  });

  it.each(VIEW_OPTIONS.map((r) => [r.key, r]))(
    '%s: a bad value falls back, a good one is saved and has a control',
    (key, row) => {
      expect(DEFAULT_VIEW[key]).toBe(row.default);
      expect(validateView({ [key]: 'no-such-value' })[key]).toBe(row.default);
      const value = row.type === 'boolean' ? !row.default : row.values.find((v) => v !== row.default);
      const view = validateView({ [key]: value });
      expect(view[key]).toBe(value);
      const saved = JSON.parse(JSON.stringify(serialize(makeDoc(points), view)));
      expect(deserialize(saved).view[key]).toBe(value);
      const panel = createPanel(translator('zh'), handlers, String);
      expect(panel.sections[row.control.section].querySelector(`[data-key="${key}"]`)).not.toBeNull();
      expect(MESSAGES.zh).toHaveProperty([row.label]);
    },
  );
});

describe('the car settings table', () => {
  it.each(CAR_SETTINGS.map((r) => [r.key, r]))('%s: refused with its name, defaulted, and in the car panel', (key, row) => {
    expect(createCar()[key]).toBe(row.default);
    expect(() => validateCarSettings({ [key]: 'no-such-value' })).toThrow(key);
    const value = row.type === 'number' ? row.max : row.values[row.values.length - 1];
    expect(validateCarSettings({ [key]: value })[key]).toBe(value);
    const panel = createCarPanel(
      translator('en'),
      /** @type {any} */ ({ togglePlay: noop, reset: noop, scrub: noop, setCar: noop }),
    );
    const control = panel.element.querySelector(`#car-${key}`);
    expect(control).not.toBeNull();
    if (row.type === 'number') expect([control.min, control.max, control.step]).toEqual([row.min, row.max, row.step].map(String));
    else expect([...control.options].map((o) => o.value)).toEqual(row.values);
  });
});

describe('the timing settings table', () => {
  /** A value the row accepts that is not its default, and ones it refuses. */
  const good = (row) => (row.type === 'enum' ? row.values.at(-1) : row.type === 'easing' ? 'steps(3, jump-both)' : row.max);
  const refused = (row) => (row.type === 'number' ? [row.min - 1, 'abc', Infinity] : ['no-such-value', 3]);

  it.each(TIMING_SETTINGS.map((r) => [r.key, r]))(
    '%s: refused with its name, saved, restored, shared, in the panel',
    (key, row) => {
      expect(DEFAULT_TIMING[key]).toBe(row.default);
      for (const value of refused(row))
        expect(() => validateDoc({ points, timing: { [key]: value } }), String(value)).toThrow(key);
      const value = good(row);
      const doc = makeDoc(points, { timing: { ...DEFAULT_TIMING, [key]: value } });
      const saved = JSON.parse(JSON.stringify(serialize(doc, DEFAULT_VIEW)));
      expect(saved.timing[key]).toBe(value);
      expect(deserialize(saved).doc.timing[key]).toBe(value);
      expect(decodeShare(encodeShare(doc))?.timing[key]).toBe(value);
      // Its control: the speed is the slider the car has always had; the rest are timing-<key>.
      const panel = createTimingPanel(translator('en'), /** @type {any} */ ({ setTiming: noop, setKnotSpeed: noop }));
      const control = panel.element.querySelector(key === 'speed' ? '#car-speed' : `#timing-${key}`);
      expect(control, key).not.toBeNull();
      if (row.type === 'number')
        expect([control.min, control.max, control.step]).toEqual([row.min, row.max, row.step].map(String));
      if (row.type === 'enum') expect([...control.options].map((o) => o.value)).toEqual(row.values);
      for (const lang of ['en', 'zh']) {
        for (const k of [row.label, row.unit, ...(row.type === 'enum' ? row.values.map((v) => `timing.${key}.${v}`) : [])]) {
          if (k) expect(MESSAGES[lang], `${lang} ${k}`).toHaveProperty([k]);
        }
      }
    },
  );

  it('shows each kind its own settings, and the selected point’s speed under keys', () => {
    const panel = createTimingPanel(translator('en'), /** @type {any} */ ({ setTiming: noop, setKnotSpeed: noop }));
    for (const kind of TIMING_SETTING.kind.values) {
      const state = { doc: makeDoc(points, { timing: { ...DEFAULT_TIMING, kind } }), selected: 1 };
      panel.update(/** @type {any} */ (state), false);
      const shown = [...panel.element.querySelectorAll('[data-timing]')]
        .filter((el) => !el.hidden)
        .map((el) => el.getAttribute('data-timing'));
      const rows = TIMING_SETTINGS.filter((r) => r.kinds.includes(kind)).map((r) => r.key);
      expect(shown).toEqual([...rows, ...(kind === 'keys' ? ['knotSpeed'] : [])]);
    }
  });
});
