import { createTiming } from '../motion/createTiming.js';
import { createPath } from '../spline/index.js';
import { UserError, valueOf } from '../state/userError.js';
import { timingProfile } from '../state/timingSettings.js';
import { num } from './motionPlan.js';

/** The frame rates a motion may be sampled at: enough for video and game engines. */
const FPS = Object.freeze({ min: 1, max: 240 });

/**
 * The car's motion sampled frame by frame, for game engines and video tools: at t = 0, 1/fps, …
 * over the passes the loop mode makes (one pass; two for ping-pong, the way back replaying the
 * timing backwards, the car turned round), each frame's time (s), distance along the path (px),
 * position (world px), heading (degrees, clockwise on screen from +x) and speed (px/s).
 * @param {import('../state/document.js').Doc} doc
 * @param {{ fps?: number, loop?: 'once' | 'loop' | 'pingpong' }} [options] fps ∈ [1, 240], 60 by default
 * @param {{ path: import('../spline/createPath.js').Path, timing: import('../motion/createTiming.js').Timing }} [made]
 *   the work's path and timing, when the caller has them already
 * @returns {{ t: number, distance: number, x: number, y: number, angle_deg: number, speed: number }[]}
 */
export function motionFrames(doc, options = {}, made = pathAndTiming(doc)) {
  const fps = options.fps ?? 60;
  if (typeof fps !== 'number' || !Number.isFinite(fps) || fps < FPS.min || fps > FPS.max) {
    throw new UserError(
      'number.outOfRange',
      { name: 'fps', min: FPS.min, max: FPS.max, value: valueOf(fps) },
      `fps must be a number in [${FPS.min}, ${FPS.max}], got ${String(fps)}`,
    );
  }
  const { path, timing } = made;
  const T = timing.duration;
  const passes = options.loop === 'pingpong' ? 2 : 1;
  const count = T > 0 ? Math.floor(passes * T * fps + 1e-9) + 1 : 1;
  const frames = [];
  const p = { x: 0, y: 0, angle: 0, segment: 0, u: 0 };
  for (let i = 0; i < count; i++) {
    const t = i / fps;
    const back = T > 0 && t > T;
    const tau = back ? 2 * T - t : Math.min(t, T);
    const distance = path.length > 0 ? Math.min(path.length, Math.max(0, timing.distanceAt(tau))) : 0;
    path.pointAt(distance, p);
    const angle = ((p.angle + (back ? Math.PI : 0)) * 180) / Math.PI;
    const speed = path.length > 0 ? Math.abs(timing.velocityAt(tau)) : 0;
    frames.push({ t, distance, x: p.x, y: p.y, angle_deg: ((angle + 540) % 360) - 180, speed });
  }
  return frames;
}

/**
 * The frames as CSV: a header and one row a frame.
 * @param {{ doc: import('../state/document.js').Doc, car?: { loop: 'once' | 'loop' | 'pingpong' } }} work
 * @param {{ fps?: number, loop?: 'once' | 'loop' | 'pingpong' }} [options]
 */
export function exportCsv({ doc, car }, options = {}) {
  const frames = motionFrames(doc, { loop: car?.loop, ...options });
  const rows = frames.map((f) => [f.t, f.distance, f.x, f.y, f.angle_deg, f.speed].map(num).join(','));
  return { filename: 'cardinal-path.csv', mime: 'text/csv', text: ['t,distance,x,y,angle_deg,speed', ...rows].join('\n') + '\n' };
}

/**
 * The frames as JSON: `{ fps, duration, frames: [{ t, distance, x, y, angle_deg, speed }] }`,
 * duration: one pass, s (ping-pong's frames run over two).
 * @param {{ doc: import('../state/document.js').Doc, car?: { loop: 'once' | 'loop' | 'pingpong' } }} work
 * @param {{ fps?: number, loop?: 'once' | 'loop' | 'pingpong' }} [options]
 */
export function exportJsonFrames({ doc, car }, options = {}) {
  const fps = options.fps ?? 60;
  const made = pathAndTiming(doc);
  const frames = motionFrames(doc, { loop: car?.loop, ...options }, made);
  const text = JSON.stringify({ fps, duration: made.timing.duration, frames }, null, 1);
  return { filename: 'cardinal-path.frames.json', mime: 'application/json', text };
}

/** The work's path and its timing, made once for a frame export. @param {import('../state/document.js').Doc} doc */
function pathAndTiming(doc) {
  const path = createPath(doc.points, doc);
  return { path, timing: createTiming(path, timingProfile(doc.timing, doc.points)) };
}
