import { describe, expect, it } from 'vitest';
import { createSpeedTrace } from '../../src/car/speedTrace.js';

describe('createSpeedTrace', () => {
  it('keeps the last `capacity` entries, oldest first', () => {
    const trace = createSpeedTrace(3);
    for (let i = 1; i <= 5; i++) trace.push(i / 10, i * 100);
    const seen = [];
    trace.forEach((f, v) => seen.push([f, v]));
    expect(seen).toEqual([
      [0.3, 300],
      [0.4, 400],
      [0.5, 500],
    ]);
    trace.clear();
    expect(trace.count).toBe(0);
  });
});
