/**
 * Finds which interval of an ascending table a value falls in, O(log n) by bisection, and O(1)
 * for the car's queries, which move forward a little each frame: the last answer and its
 * neighbour are tried first.
 * @param {Float64Array} table ascending breakpoints, table[0] … table[m] (m ≥ 1 intervals)
 * @returns {(value: number) => number} the i ∈ [0, m − 1] with table[i] ≤ value < table[i + 1]
 *   (clamped to the first and last interval)
 */
export function createCursor(table) {
  const last = table.length - 2;
  let i = 0;
  return (value) => {
    if (last <= 0) return 0;
    if (table[i] <= value && value < table[i + 1]) return i;
    if (i < last && table[i + 1] <= value && value < table[i + 2]) return ++i;
    let lo = 0;
    let hi = last;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (table[mid] <= value) lo = mid;
      else hi = mid - 1;
    }
    i = lo;
    return i;
  };
}
