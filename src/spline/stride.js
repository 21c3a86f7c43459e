/** Numbers stored per segment in a coefficient array: ax, bx, cx, dx, ay, by, cy, dy. */
export const STRIDE = 8;
