import { buildSpline, CURVE_OPTION, moveSplinePoint, sampleBuilt, setKnotValue, updateSamples } from '../spline/index.js';
import { VIEW_OPTIONS } from './viewOptions.js';

/** The tensions the compare overlay draws. */
export const COMPARE_TENSIONS = Object.freeze([0, 0.25, 0.5, 0.75, 1]);

/** The families whose τ the compare overlay varies: the row's own list (viewOptions.js). */
const COMPARED = /** @type {readonly string[]} */ (VIEW_OPTIONS.find((r) => r.key === 'compare')?.families ?? []);

/**
 * @typedef {{ tension: number, samples: Float64Array, spline: import('../spline/buildSpline.js').Spline }} TensionGhost
 * @typedef {{ curve: string, samples: Float64Array, same: string | null,
 *   spline: import('../spline/buildSpline.js').Spline }} FamilyGhost same: the family whose curve
 *   it is number for number (this curve's, or an earlier ghost's), null for a curve of its own
 * @typedef {{ ghosts: TensionGhost[] | null, familyGhosts: FamilyGhost[] | null }} Ghosts
 */

/**
 * The compare overlays the view asks for, each ghost a built spline and its samples: the curve
 * at each τ of COMPARE_TENSIONS (what the τ slider would give; points with their own τ keep it),
 * for the families τ enters, and the curve as each other family draws it.
 * @param {import('./document.js').Doc} doc @param {import('./document.js').View} view
 * @param {Float64Array} samples this curve's
 * @returns {Ghosts}
 */
export function makeGhosts(doc, view, samples) {
  const made = (/** @type {object} */ options) => {
    const spline = buildSpline(doc.points, { ...doc, ...options });
    return { spline, samples: sampleBuilt(spline) };
  };
  const ghosts =
    view.compare && COMPARED.includes(doc.curve) ? COMPARE_TENSIONS.map((tension) => ({ tension, ...made({ tension }) })) : null;
  if (!view.compareFamilies) return { ghosts, familyGhosts: null };
  const families = /** @type {readonly string[]} */ (CURVE_OPTION.curve.values).filter((f) => f !== doc.curve);
  /** @type {FamilyGhost[]} */
  const familyGhosts = families.map((curve) => ({ curve, ...made({ curve }), same: null }));
  sameCurves(familyGhosts, doc.curve, samples);
  return { ghosts, familyGhosts };
}

/**
 * The ghosts after the same local edit the curve had (one point moved, or one point's own
 * value): each ghost's spline is updated in place, only the segments the edit reaches in its
 * family resampled (all of them for the natural spline, whose solve is global). O(changed) for
 * the local families, where a full resample was O(n) per ghost per frame.
 * @param {Ghosts} ghosts made by makeGhosts for the previous document (updated in place)
 * @param {import('./document.js').Doc} doc the new one
 * @param {{ kind: 'move', index: number } | { kind: 'knot', index: number, key: string }} change
 * @param {Float64Array} samples this curve's, already updated
 * @returns {Ghosts} the same ghosts
 */
export function updateGhosts(ghosts, doc, change, samples) {
  const p = /** @type {Record<string, unknown>} */ (doc.points[change.index]);
  /** @param {import('../spline/buildSpline.js').Spline} spline */
  const edit = (spline) =>
    change.kind === 'move'
      ? moveSplinePoint(spline, change.index, /** @type {number} */ (p.x), /** @type {number} */ (p.y))
      : setKnotValue(
          spline,
          change.index,
          /** @type {'tension'} */ (change.key),
          /** @type {number | undefined} */ (p[change.key]),
        );
  for (const g of [...(ghosts.ghosts ?? []), ...(ghosts.familyGhosts ?? [])]) updateSamples(g.samples, g.spline, edit(g.spline));
  if (ghosts.familyGhosts) sameCurves(ghosts.familyGhosts, doc.curve, samples);
  return ghosts;
}

/**
 * Marks each family ghost that draws this very curve, or an earlier ghost's.
 * @param {FamilyGhost[]} ghosts @param {string} curve this curve's family @param {Float64Array} samples this curve's
 */
function sameCurves(ghosts, curve, samples) {
  const equal = (/** @type {Float64Array} */ a, /** @type {Float64Array} */ b) =>
    a.length === b.length && a.every((v, i) => v === b[i]);
  ghosts.forEach((g, i) => {
    g.same = equal(g.samples, samples)
      ? curve
      : (ghosts.slice(0, i).find((h) => h.same === null && equal(g.samples, h.samples))?.curve ?? null);
  });
}
