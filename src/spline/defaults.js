import { CURVE_OPTION, CURVE_OPTIONS } from './curveOptions.js';

/**
 * The spline options' defaults, read from the option table (curveOptions.js), so the library,
 * the documents and the panel can never disagree. τ 0.5, Kochanek–Bartels' c = b = 0, grain 20, open, the lab's duplicated
 * end points, uniform α = 0, the Cardinal family.
 * @type {Readonly<{ curve: 'cardinal' | 'kochanek-bartels' | 'b-spline' | 'natural', tension: number, continuity: number, bias: number, grain: number, closed: boolean,
 *   ends: 'duplicate' | 'reflect', alpha: number }>}
 */
export const DEFAULTS = Object.freeze(/** @type {any} */ (Object.fromEntries(CURVE_OPTIONS.map((r) => [r.key, r.default]))));

/** The values `ends` accepts. */
export const END_CONDITIONS = /** @type {readonly ('duplicate' | 'reflect')[]} */ (CURVE_OPTION.ends.values);

/** Named parametrizations, α for each: { uniform: 0, centripetal: 0.5, chordal: 1 }, from α's row. */
export const PARAMETRIZATIONS = Object.freeze(
  /** @type {Record<string, number>} */ (
    Object.fromEntries((CURVE_OPTION.alpha.values ?? []).map((v) => [CURVE_OPTION.alpha.valueNotes?.[v], v]))
  ),
);
