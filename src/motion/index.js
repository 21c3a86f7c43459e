// The public API of the timing core: pure functions, a path and a profile in, exact timings out, no DOM.
export { createTiming, TIMING_KINDS } from './createTiming.js';
export { constantTiming } from './constantTiming.js';
export { easedTiming } from './easedTiming.js';
export { keysTiming } from './keysTiming.js';
export { limitsTiming, LIMITS } from './limitsTiming.js';
export { parseEasing, bezierOf, NAMED_EASINGS } from './easing.js';
export { cubicBezier } from './cubicBezier.js';
export { sampleTiming } from './sampleTiming.js';
export { progressStops } from './progressStops.js';
export { timeTicks, MAX_TICKS } from './timeTicks.js';

/** @typedef {import('./createTiming.js').Timing} Timing */
/** @typedef {import('./createTiming.js').TimingProfile} TimingProfile */
/** @typedef {import('./easing.js').Easing} Easing */
