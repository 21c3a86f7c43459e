/**
 * Where a segment's speed |P′(u)| comes nearest to vanishing, exactly: P′(u) read as the complex
 * number x′(u) + i·y′(u) is a quadratic in u, A·u² + B·u + C with A = 3(a_x + i a_y),
 * B = 2(b_x + i b_y), C = c_x + i c_y, so |P′(u)| = |A|·|u − z₁|·|u − z₂| for its two complex
 * roots z = r + i·w. A real u near r with |w| small is a cusp or a tight turn: the speed there
 * is √((u − r)² + w²) times something smooth, a kink at the scale |w| that Gauss–Legendre on a
 * whole piece cannot see. (A linear P′, A = 0, has one root; a constant one none.)
 * @param {Float64Array} coeffs 8 per segment @param {number} o the segment's offset
 * @param {Float64Array} out [r₁, |w₁|, r₂, |w₂|, lead] (u units), the roots there are, and
 *   lead = |A| (|B| when linear, |C| when constant): speed = lead · ∏ √((u − r)² + w²)
 * @returns {number} how many roots: 0, 1 or 2
 */
export function speedRoots(coeffs, o, out) {
  const scale =
    3 * (Math.abs(coeffs[o]) + Math.abs(coeffs[o + 4])) +
    2 * (Math.abs(coeffs[o + 1]) + Math.abs(coeffs[o + 5])) +
    Math.abs(coeffs[o + 2]) +
    Math.abs(coeffs[o + 6]);
  if (!(scale > 0) || !Number.isFinite(scale)) {
    out[4] = 0;
    return 0;
  }
  // In units of the scale: the roots depend only on ratios, and nothing under- or overflows.
  // (1 / scale overflows below 5.6e-309: subnormal coefficients are raised by 2⁶⁰⁰ first.)
  const pre = scale < 1e-290 ? 2 ** 600 : 1;
  const ar = 3 * ((coeffs[o] * pre) / (scale * pre));
  const ai = 3 * ((coeffs[o + 4] * pre) / (scale * pre));
  const br = 2 * ((coeffs[o + 1] * pre) / (scale * pre));
  const bi = 2 * ((coeffs[o + 5] * pre) / (scale * pre));
  const cr = (coeffs[o + 2] * pre) / (scale * pre);
  const ci = (coeffs[o + 6] * pre) / (scale * pre);
  const a2 = ar * ar + ai * ai;
  if (a2 <= 1e-28) {
    const b2 = br * br + bi * bi;
    if (b2 <= 1e-28) {
      out[4] = Math.sqrt(cr * cr + ci * ci) * scale;
      return 0;
    }
    // z = −C / B
    out[0] = -(cr * br + ci * bi) / b2;
    out[1] = Math.abs((ci * br - cr * bi) / b2);
    out[4] = Math.sqrt(b2) * scale;
    return 1;
  }
  // The discriminant B² − 4AC and its square root, with the sign that avoids cancellation.
  const dr = br * br - bi * bi - 4 * (ar * cr - ai * ci);
  const di = 2 * br * bi - 4 * (ar * ci + ai * cr);
  const mod = Math.sqrt(dr * dr + di * di);
  const s = Math.sqrt((mod + Math.abs(dr)) / 2);
  let sr = 0;
  let si = 0;
  if (s > 0 && dr >= 0) {
    sr = s;
    si = di / (2 * s);
  } else if (s > 0) {
    sr = Math.abs(di) / (2 * s);
    si = di >= 0 ? s : -s;
  }
  if (br * sr + bi * si < 0) {
    sr = -sr;
    si = -si;
  }
  // q = −(B + √D) / 2; z₁ = q / A, z₂ = C / q.
  const qr = -(br + sr) / 2;
  const qi = -(bi + si) / 2;
  out[0] = (qr * ar + qi * ai) / a2;
  out[1] = Math.abs((qi * ar - qr * ai) / a2);
  const q2 = qr * qr + qi * qi;
  if (q2 > 0) {
    out[2] = (cr * qr + ci * qi) / q2;
    out[3] = Math.abs((ci * qr - cr * qi) / q2);
  } else {
    // B = C = 0: a double root at 0.
    out[2] = out[0];
    out[3] = out[1];
  }
  out[4] = Math.sqrt(a2) * scale;
  return 2;
}
