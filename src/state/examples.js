import { UserError, valueOf } from './userError.js';

/**
 * Built-in example paths, in a unit box [0, 1]², mapped to the canvas when loaded so that they
 * fit any window. Each one shows something: the S-road the first view, the loop and the
 * racetrack a closed curve, the zig-zag the cusps that uniform parametrization makes.
 */
export const EXAMPLES = Object.freeze({
  road: {
    closed: false,
    points: [
      [0.05, 0.78],
      [0.2, 0.45],
      [0.38, 0.27],
      [0.55, 0.45],
      [0.66, 0.7],
      [0.82, 0.76],
      [0.95, 0.38],
    ],
  },
  loop: {
    closed: false,
    points: [
      [0.08, 0.8],
      [0.36, 0.68],
      [0.6, 0.3],
      [0.44, 0.14],
      [0.3, 0.34],
      [0.54, 0.7],
      [0.92, 0.78],
    ],
  },
  racetrack: {
    closed: true,
    points: [
      [0.2, 0.22],
      [0.5, 0.16],
      [0.8, 0.22],
      [0.9, 0.5],
      [0.8, 0.8],
      [0.5, 0.7],
      [0.2, 0.8],
      [0.1, 0.5],
    ],
  },
  zigzag: {
    closed: false,
    points: [
      [0.06, 0.78],
      [0.14, 0.22],
      [0.2, 0.3],
      [0.44, 0.78],
      [0.5, 0.72],
      [0.58, 0.24],
      [0.92, 0.74],
    ],
  },
});

/** @typedef {keyof typeof EXAMPLES} ExampleName */

/**
 * The example's points mapped into a width × height area with a margin.
 * @param {string} name one of Object.keys(EXAMPLES)
 * @param {number} width CSS px, > 0
 * @param {number} height CSS px, > 0
 * @returns {{ points: {x: number, y: number}[], closed: boolean }}
 * @throws {RangeError} for an unknown name
 */
export function examplePoints(name, width, height) {
  const example = /** @type {Record<string, {closed: boolean, points: number[][]}>} */ (EXAMPLES)[name];
  if (!example) {
    const names = Object.keys(EXAMPLES).join(', ');
    throw new UserError('example.unknown', { name: valueOf(name), names }, `unknown example '${name}': use one of ${names}`);
  }
  const margin = Math.min(40, width * 0.05, height * 0.05);
  const w = Math.max(1, width - 2 * margin);
  const h = Math.max(1, height - 2 * margin);
  return {
    closed: example.closed,
    points: example.points.map(([u, v]) => ({ x: round(margin + u * w), y: round(margin + v * h) })),
  };
}

/** @param {number} v */
const round = (v) => Math.round(v * 10) / 10;
