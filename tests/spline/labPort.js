/**
 * The lab's algorithm, ported literally from the seed text (shared/seed), with its two bugs fixed:
 * the slider value becomes s = (1 − τ)/2, and the last control point is emitted. The tests
 * compare sampleSpline against it, and the benchmark times it.
 */
/**
 * @param {number[][]} points control points as [x, y] pairs, n ≥ 2
 * @param {number} grain samples per segment
 * @param {number} tension τ
 * @returns {number[][]} the samples as [x, y] pairs
 */
export function labSpline(points, grain, tension) {
  function GetCardinalMatrix(a1) {
    const m = new Array(16);
    m[0] = -a1;
    m[1] = 2.0 - a1;
    m[2] = a1 - 2;
    m[3] = a1;
    m[4] = 2 * a1;
    m[5] = a1 - 3;
    m[8] = -a1;
    m[9] = 0;
    m[12] = 0;
    m[13] = 1;
    m[6] = 3 - 2 * a1;
    m[7] = -a1;
    m[10] = a1;
    m[11] = 0;
    m[14] = 0;
    m[15] = 0;
    return m;
  }
  function Matrix(p0, p1, p2, p3, u, m) {
    const a = m[0] * p0 + m[1] * p1 + m[2] * p2 + m[3] * p3;
    const b = m[4] * p0 + m[5] * p1 + m[6] * p2 + m[7] * p3;
    const c = m[8] * p0 + m[9] * p1 + m[10] * p2 + m[11] * p3;
    const d = m[12] * p0 + m[13] * p1 + m[14] * p2 + m[15] * p3;
    return d + u * (c + u * (b + u * a));
  }
  const jd = [];
  const n0 = points.length;
  for (let i = 1; i <= n0; i++) jd[i] = points[i - 1];
  jd[0] = points[0];
  jd[n0 + 1] = points[n0 - 1];
  const knots = jd;
  const Spline = [];
  const alpha = [];
  const m = GetCardinalMatrix((1 - tension) / 2);
  for (let i = 0; i < grain; i++) alpha[i] = (i * 1.0) / grain;
  let kml = 0,
    k0 = 1,
    k1 = 2,
    k2 = 3;
  for (let i = 1; i < n0; i++) {
    for (let j = 0; j < grain; j++) {
      const cpx = Matrix(knots[kml][0], knots[k0][0], knots[k1][0], knots[k2][0], alpha[j], m);
      const cpy = Matrix(knots[kml][1], knots[k0][1], knots[k1][1], knots[k2][1], alpha[j], m);
      Spline.push([cpx, cpy]);
    }
    kml++;
    k0++;
    k1++;
    k2++;
  }
  Spline.push(points[n0 - 1]);
  return Spline;
}
