/**
 * The spline options and their defaults, in one place. The UI reads its initial slider values
 * from here too, so the library and the page can never disagree.
 *
 * - `tension` τ: 0.5. τ = 0 is Catmull-Rom, τ = 1 gives straight chords (see cardinalMatrix).
 * - `grain`: 20 samples per segment, an integer ≥ 1.
 * - `closed`: false. A closed curve needs at least 3 points; with fewer it behaves as open.
 * - `ends`: 'duplicate' (the lab's phantom points p₋₁ = p₀, pₙ = pₙ₋₁) or 'reflect'
 *   (p₋₁ = 2p₀ − p₁, pₙ = 2pₙ₋₁ − pₙ₋₂, as three.js does).
 * - `alpha` α ∈ [0, 1]: 0 uniform (the lab's), 0.5 centripetal, 1 chordal.
 */
export const DEFAULTS = Object.freeze({
  tension: 0.5,
  grain: 20,
  closed: false,
  ends: 'duplicate',
  alpha: 0,
});

/** The values `ends` accepts. */
export const END_CONDITIONS = Object.freeze(['duplicate', 'reflect']);

/** Named parametrizations, α for each. */
export const PARAMETRIZATIONS = Object.freeze({ uniform: 0, centripetal: 0.5, chordal: 1 });
