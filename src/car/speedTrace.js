/**
 * The car's actual speed against where it is, for the live plot: a fixed ring of the last
 * `capacity` frames, so a long drive uses no more memory.
 * @param {number} [capacity] frames kept, integer ≥ 2
 */
export function createSpeedTrace(capacity = 600) {
  const fraction = new Float64Array(capacity);
  const speed = new Float64Array(capacity);
  let count = 0;
  let head = 0;
  return {
    capacity,
    /** @param {number} f position ∈ [0, 1] @param {number} v px/s */
    push(f, v) {
      fraction[head] = f;
      speed[head] = v;
      head = (head + 1) % capacity;
      count = Math.min(count + 1, capacity);
    },
    clear() {
      count = 0;
      head = 0;
    },
    get count() {
      return count;
    },
    /** @param {(f: number, v: number) => void} fn oldest first */
    forEach(fn) {
      const start = (head - count + capacity) % capacity;
      for (let i = 0; i < count; i++) {
        const j = (start + i) % capacity;
        fn(fraction[j], speed[j]);
      }
    },
  };
}

/** @typedef {ReturnType<typeof createSpeedTrace>} SpeedTrace */
