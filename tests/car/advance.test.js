import { describe, expect, it } from 'vitest';
import { advance as advanceTimed, atLoopEnd, carTime } from '../../src/car/advance.js';
import { carPose } from '../../src/car/carPose.js';
import { createCar, MAX_DT } from '../../src/car/carState.js';
import { fractionOfSample, labSamplesPerFrame } from '../../src/car/labStepping.js';
import { createTiming } from '../../src/motion/createTiming.js';
import { createPath, sampleSpline } from '../../src/spline/index.js';

/**
 * Most of these drive at one constant speed, as the car did before the timing model: the test's
 * car carries that speed, and each step gets the constant timing (and the lab's N) from it.
 */
const driving = ({ speed, ...settings }) => ({ ...createCar(settings), speed, playing: true });
const constant = (path, speed) => createTiming(path, { kind: 'constant', speed });
const advance = (car, dt, path, { grain }) =>
  advanceTimed(car, dt, path, { grain, speed: car.speed, timing: constant(path, car.speed ?? 200) });

const road = [
  { x: 0, y: 300 },
  { x: 150, y: 100 },
  { x: 300, y: 300 },
  { x: 450, y: 100 },
  { x: 600, y: 300 },
];
const line = [
  { x: 0, y: 0 },
  { x: 1000, y: 0 },
];
const circle = Array.from({ length: 12 }, (_, i) => ({
  x: 300 + 200 * Math.cos((i / 12) * 2 * Math.PI),
  y: 300 + 200 * Math.sin((i / 12) * 2 * Math.PI),
}));

/** Drives `frames` steps of `dt` and returns the arc-length distance covered in each. */
function distances(path, car, dt, frames, grain = 20) {
  const out = [];
  let c = car;
  for (let i = 0; i < frames; i++) {
    const next = advance(c, dt, path, { grain });
    out.push((next.fraction - c.fraction) * path.length);
    c = next;
  }
  return { out, car: c };
}

describe('advance by arc length', () => {
  it.each([1, 100])('covers equal distances in equal times on straight and curved parts (grain %i)', (grain) => {
    for (const pts of [line, road]) {
      const path = createPath(pts, { grain });
      const { out } = distances(path, { ...driving({ speed: 240, loop: 'once' }) }, 1 / 60, 60, grain);
      const expected = 240 / 60;
      expect(out).toHaveLength(60);
      for (const d of out) expect(Math.abs(d - expected) / expected).toBeLessThanOrEqual(0.005);
    }
  });

  it('moves the set speed on screen: the curve between two frames is speed·dt long', () => {
    const path = createPath(road);
    let car = { ...driving({ speed: 300, loop: 'once' }) };
    for (let i = 0; i < 100; i++) {
      const a = carPose(car, path);
      car = advance(car, 1 / 60, path, { grain: 20 });
      const b = carPose(car, path);
      const pa = path.pointAt(a.distance);
      const pb = path.pointAt(b.distance);
      expect(path.distanceAt(pb.segment, pb.u) - path.distanceAt(pa.segment, pa.u)).toBeCloseTo(5, 6);
      // and the straight chord is never longer than that, nor much shorter in these bends
      const chord = Math.hypot(b.x - a.x, b.y - a.y);
      expect(chord).toBeLessThanOrEqual(5 + 1e-6);
      expect(chord).toBeGreaterThan(4.5);
    }
  });

  it('takes the same lap time at 60 Hz and at 144 Hz (±1 %)', () => {
    const path = createPath(circle, { closed: true });
    const lap = (hz) => {
      let car = { ...driving({ speed: 500, loop: 'once' }) };
      let t = 0;
      while (car.playing && t < 60) {
        car = advance(car, 1 / hz, path, { grain: 20 });
        t += 1 / hz;
      }
      return t;
    };
    const a = lap(60);
    const b = lap(144);
    expect(Math.abs(a - b) / a).toBeLessThanOrEqual(0.01);
    expect(a).toBeCloseTo(path.length / 500, 1);
  });

  it('moves by at most one clamped step after a 5 s gap', () => {
    const path = createPath(line);
    const car = { ...driving({ speed: 100 }) };
    const next = advance(car, 5, path, { grain: 20 });
    expect((next.fraction - car.fraction) * path.length).toBeCloseTo(100 * MAX_DT, 9);
    expect(advance(car, -3, path, { grain: 20 }).fraction).toBe(0);
    expect(advance(car, NaN, path, { grain: 20 }).fraction).toBe(0);
  });

  it('does nothing while paused or on an empty path', () => {
    const car = createCar();
    expect(advance(car, 0.05, createPath(road), { grain: 20 })).toBe(car);
    const playing = { ...car, playing: true };
    expect(advance(playing, 0.05, createPath([]), { grain: 20 })).toBe(playing);
  });

  it('reverses at both ends in ping-pong, keeping the distance', () => {
    const path = createPath(line);
    let car = { ...driving({ speed: 1000, loop: 'pingpong' }), fraction: 0.95 };
    car = advance(car, 0.1, path, { grain: 20 });
    expect(car.direction).toBe(-1);
    expect(car.fraction).toBeCloseTo(0.95, 9);
    expect(Math.cos(carPose(car, path).angle)).toBeCloseTo(-1, 9); // facing back along −x
    car = { ...car, fraction: 0.02, time: null };
    car = advance(car, 0.1, path, { grain: 20 });
    expect(car.direction).toBe(1);
    expect(car.fraction).toBeCloseTo(0.08, 9);
  });

  it('wraps in loop mode and stops at the end once', () => {
    const path = createPath(line);
    const looped = advance({ ...driving({ speed: 1000, loop: 'loop' }), fraction: 0.95 }, 0.1, path, {
      grain: 20,
    });
    expect(looped.fraction).toBeCloseTo(0.05, 9);
    expect(looped.playing).toBe(true);
    const once = advance({ ...driving({ speed: 1000, loop: 'once' }), fraction: 0.95 }, 0.1, path, {
      grain: 20,
    });
    expect(once).toMatchObject({ fraction: 1, playing: false });
    expect(atLoopEnd(-5, 100, -1, 'pingpong')).toEqual({ s: 5, direction: 1, playing: true });
  });

  it('keeps the heading continuous across ±π, laps after laps', () => {
    const path = createPath(circle, { closed: true, tension: 0 });
    let car = { ...driving({ speed: 400, loop: 'loop' }) };
    let prev = carPose(car, path).angle;
    car = { ...car, heading: prev };
    for (let i = 0; i < 600; i++) {
      car = advance(car, 1 / 60, path, { grain: 20 });
      expect(Math.abs(car.heading - prev)).toBeLessThan(0.3);
      prev = car.heading;
    }
    // three laps and more: the unwrapped heading has grown past 2π
    expect(Math.abs(car.heading)).toBeGreaterThan(2 * Math.PI);
  });

  it('keeps a finite, sensible heading at coincident points', () => {
    const pts = [
      { x: 0, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 0 },
      { x: 100, y: 100 },
    ];
    const path = createPath(pts, { tension: 1 });
    let car = { ...driving({ speed: 60, loop: 'once' }) };
    for (let i = 0; i < 400 && car.playing; i++) {
      car = advance(car, 1 / 60, path, { grain: 20 });
      expect(Number.isFinite(car.heading)).toBe(true);
    }
    expect(car.heading).toBeCloseTo(Math.PI / 2, 6);
  });
});

describe('the lab motion', () => {
  it('reproduces the lab stepping: N = ⌈speed/100⌉ samples per frame, whatever dt', () => {
    const grain = 10;
    const path = createPath(road, { grain });
    const samples = sampleSpline(road, { grain });
    let car = { ...driving({ speed: 250, mode: 'lab', loop: 'once' }) };
    expect(labSamplesPerFrame(250)).toBe(3);
    for (let frame = 1; frame <= 12; frame++) {
      car = advance(car, frame % 2 ? 1 / 30 : 1 / 144, path, { grain });
      const pose = carPose(car, path);
      expect(pose.x).toBeCloseTo(samples[2 * 3 * frame], 6);
      expect(pose.y).toBeCloseTo(samples[2 * 3 * frame + 1], 6);
    }
  });

  it('swings in speed with the sample spacing, where arc length stays flat', () => {
    const grain = 8;
    const path = createPath(road, { grain, tension: 0 });
    const lab = distances(path, { ...driving({ speed: 100, mode: 'lab', loop: 'once' }) }, 1 / 60, 30, grain).out;
    const arc = distances(path, { ...driving({ speed: 100, loop: 'once' }) }, 1 / 60, 30, grain).out;
    const spread = (xs) => Math.max(...xs) / Math.min(...xs);
    expect(spread(lab)).toBeGreaterThan(1.2);
    expect(spread(arc.slice(0, -1))).toBeLessThan(1.001);
    expect(fractionOfSample(path, grain, 0)).toBe(0);
  });
});

describe('advance in time, by the timing', () => {
  const path = createPath(road);
  const eased = createTiming(path, { kind: 'eased', duration: 4, easing: 'ease-in-out' });
  const options = { grain: 20, speed: 200, timing: eased };
  /** Steps a car `frames` times by `dt`, returning the last. */
  const run = (car, frames, dt = 1 / 60, opts = options) => {
    let c = car;
    for (let i = 0; i < frames; i++) c = advanceTimed(c, dt, path, opts);
    return c;
  };

  it('puts the car where the timing says at each time: distance = distanceAt(t)', () => {
    const start = { ...createCar({ loop: 'once' }), playing: true };
    for (const [frames, t] of [
      [60, 1],
      [120, 2],
      [180, 3],
    ]) {
      const car = run(start, frames);
      expect(car.time).toBeCloseTo(t, 9);
      expect(car.fraction * path.length).toBeCloseTo(eased.distanceAt(t), 6);
    }
    // ease-in-out is symmetric: half the way at half the time
    expect(run(start, 120).fraction).toBeCloseTo(0.5, 9);
    const end = run(start, 250);
    expect(end).toMatchObject({ fraction: 1, time: 4, playing: false });
  });

  it('finds its time again from where it is after being placed by distance', () => {
    const placed = { ...createCar({ loop: 'once' }), playing: true, fraction: 0.5, time: null };
    expect(carTime(placed, path, eased)).toBeCloseTo(2, 6);
    const next = advanceTimed(placed, 0.5, path, { ...options, timing: eased });
    expect(next.time).toBeCloseTo(2 + MAX_DT, 6);
  });

  it('replays the timing backwards on the way back in ping-pong, facing back', () => {
    const car = { ...createCar({ loop: 'pingpong' }), playing: true, time: 3.95 };
    const back = run(car, 6, 1 / 60);
    expect(back.direction).toBe(-1);
    // 6 frames of 1/60 s from 3.95 s: 0.05 s out to the end and 0.05 s back
    expect(back.time).toBeCloseTo(3.95, 9);
    expect(back.fraction * path.length).toBeCloseTo(eased.distanceAt(3.95), 6);
    const pose = carPose(back, path);
    const ahead = path.pointAt(pose.distance);
    expect(Math.cos(pose.angle - ahead.angle)).toBeCloseTo(-1, 6);
    // and at t = 1 s into the return leg the car is where the outbound timing had it at 3 s
    const returned = run({ ...back, time: 4, direction: -1 }, 60);
    expect(returned.fraction * path.length).toBeCloseTo(eased.distanceAt(3), 6);
  });

  it('waits at the end while an easing overshoots, and never leaves [0, 1]', () => {
    const over = createTiming(path, { kind: 'eased', duration: 1, easing: 'cubic-bezier(0.3, 1.8, 0.7, 1.6)' });
    let car = { ...createCar({ loop: 'once' }), playing: true };
    let max = 0;
    for (let i = 0; i < 70; i++) {
      car = advanceTimed(car, 1 / 60, path, { ...options, timing: over });
      max = Math.max(max, car.fraction);
      expect(car.fraction).toBeGreaterThanOrEqual(0);
      expect(car.fraction).toBeLessThanOrEqual(1);
    }
    expect(max).toBe(1);
    expect(over.distanceAt(0.5)).toBeGreaterThan(path.length);
  });

  it('moves through a step easing’s flats: its own time goes on where the distance stands still', () => {
    const steps = createTiming(path, { kind: 'eased', duration: 2, easing: 'steps(2, jump-end)' });
    let car = { ...createCar({ loop: 'once' }), playing: true };
    car = run(car, 30, 1 / 60, { ...options, timing: steps });
    expect(car.fraction).toBe(0);
    expect(car.time).toBeCloseTo(0.5, 9);
    car = run(car, 40, 1 / 60, { ...options, timing: steps });
    expect(car.fraction).toBeCloseTo(0.5, 9);
  });

  it('after an edit keeps its time where the new timing still puts it at its place, else finds it again', () => {
    const steps = createTiming(path, { kind: 'eased', duration: 4, easing: 'steps(4, jump-end)' });
    // On a step's flat, an edit each frame (a drag) must not throw the car back to the flat's start.
    let car = { ...createCar({ loop: 'once' }), playing: true };
    for (let i = 0; i < 150; i++) car = advanceTimed({ ...car, resync: true }, 1 / 60, path, { ...options, timing: steps });
    expect(car.time).toBeCloseTo(2.5, 9);
    expect(car.fraction).toBeCloseTo(0.5, 12);
    // A constant speed changed under it: its place is kept, its time found there again.
    const slow = createTiming(path, { kind: 'constant', speed: 100 });
    const placed = { ...car, fraction: 0.5, time: 3.1, resync: true };
    expect(carTime(placed, path, slow)).toBeCloseTo((0.5 * path.length) / 100, 9);
    // In an overshoot's wait at the end (fraction 1 from 0.3 s on), its time is kept too.
    const over = createTiming(path, { kind: 'eased', duration: 1, easing: 'cubic-bezier(0.3, 2, 0.7, 2)' });
    const waiting = { ...car, fraction: 1, time: 0.5, resync: true };
    expect(carTime(waiting, path, over)).toBe(0.5);
  });

  it('ends a once drive exactly at the end, so Play starts it over', () => {
    // A length whose constant-speed pass does not divide into a whole fraction (the reviewer's case).
    const odd = createPath([
      { x: 0, y: 0 },
      { x: 134, y: 0 },
      { x: 134, y: 77 },
    ]);
    const timing = createTiming(odd, { kind: 'constant', speed: 200 });
    let car = { ...createCar({ loop: 'once' }), playing: true };
    for (let i = 0; i < 200 && car.playing; i++) car = advanceTimed(car, 1 / 60, odd, { ...options, timing });
    expect(car).toMatchObject({ fraction: 1, playing: false, ended: true });
  });

  it('stays put with a timing of no duration (a path of no length drives nowhere)', () => {
    const none = createTiming(createPath([{ x: 1, y: 1 }]), { kind: 'eased', duration: 4, easing: 'ease' });
    expect(none.duration).toBe(0);
    const car = { ...createCar(), playing: true };
    expect(advanceTimed(car, 0.05, path, { ...options, timing: none })).toMatchObject({ fraction: 0 });
  });
});
