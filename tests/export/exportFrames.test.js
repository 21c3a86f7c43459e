import { describe, expect, it } from 'vitest';
import { exportCsv, exportJsonFrames, motionFrames } from '../../src/export/exportFrames.js';
import { createTiming } from '../../src/motion/createTiming.js';
import { createPath } from '../../src/spline/index.js';
import { makeDoc } from '../../src/state/document.js';
import { DEFAULT_TIMING } from '../../src/state/timingSettings.js';

const line = makeDoc(
  [
    { x: 0, y: 0 },
    { x: 300, y: 0 },
  ],
  { timing: { ...DEFAULT_TIMING, speed: 150 } },
);

describe('the motion frame by frame', () => {
  it('samples one pass at the fps: time, distance, position, heading and speed', () => {
    const frames = motionFrames(line, { fps: 10 });
    expect(frames).toHaveLength(21); // 2 s at 10 fps, both ends
    expect(frames[5]).toEqual({ t: 0.5, distance: 75, x: 75, y: 0, angle_deg: 0, speed: 150 });
    expect(frames.at(-1)).toMatchObject({ t: 2, distance: 300, x: 300 });
  });

  it('on ping-pong adds the way back: the timing backwards, the car turned round', () => {
    const eased = makeDoc(line.points, { timing: { ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing: 'ease-in' } });
    const timing = createTiming(createPath(eased.points, eased), { kind: 'eased', duration: 2, easing: 'ease-in' });
    const frames = motionFrames(eased, { fps: 4, loop: 'pingpong' });
    expect(frames).toHaveLength(17);
    const back = frames[11]; // 2.75 s: 0.75 s into the way back
    expect(back.distance).toBeCloseTo(timing.distanceAt(1.25), 9);
    expect(Math.abs(back.angle_deg)).toBe(180);
  });

  it("gives a frame's speed from its time, so an overshooting easing's way back is its own speed", () => {
    // y1 > 1 > 0 > y2: the car goes out, comes back part of the way, and goes on.
    const easing = 'cubic-bezier(0.3, 1.5, 0.7, -0.5)';
    const doc = makeDoc(line.points, { timing: { ...DEFAULT_TIMING, kind: 'eased', duration: 2, easing } });
    const frames = motionFrames(doc, { fps: 50 });
    expect(frames.some((f, i) => i > 0 && f.distance < frames[i - 1].distance - 0.1)).toBe(true);
    // Each frame's speed is what its distances say: a central difference of the frames around it.
    let checked = 0;
    for (let i = 1; i < frames.length - 1; i++) {
      const [a, b, c] = [frames[i - 1], frames[i], frames[i + 1]];
      if (a.distance <= 0 || c.distance >= 300 || b.distance >= 299) continue;
      expect(b.speed).toBeCloseTo(Math.abs(c.distance - a.distance) / (c.t - a.t), -1);
      checked++;
    }
    expect(checked).toBeGreaterThan(40);
    // Overshooting past the end, the car waits there: it is not moving.
    const over = 'cubic-bezier(0.3, 1.6, 0.6, 1)';
    const parked = motionFrames(makeDoc(line.points, { timing: { ...doc.timing, easing: over } }), { fps: 50 });
    expect(parked.some((f) => f.distance === 300 && f.speed === 0 && f.t < 1.9)).toBe(true);
  });

  it('writes CSV and JSON, refusing an fps out of range', () => {
    const csv = exportCsv({ doc: line }, { fps: 2 }).text.split('\n');
    expect(csv[0]).toBe('t,distance,x,y,angle_deg,speed');
    expect(csv[2]).toBe('0.5,75,75,0,0,150');
    const json = JSON.parse(exportJsonFrames({ doc: line }, { fps: 2 }).text);
    expect(json.fps).toBe(2);
    expect(json.duration).toBe(2);
    expect(json.frames).toHaveLength(5);
    expect(() => motionFrames(line, { fps: 0 })).toThrow('fps must be a number in [1, 240], got 0');
  });
});
