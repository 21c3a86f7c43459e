/**
 * The car at its pose, rotated about its centre. Nothing is drawn until the image has loaded.
 * @param {CanvasRenderingContext2D} ctx
 * @param {CanvasImageSource & { complete?: boolean, naturalWidth?: number } | null} image
 * @param {{ x: number, y: number, angle: number }} pose world units, radians
 * @param {number} size car length in world units (it scales with the road); the height follows
 *   the image's aspect ratio
 * @param {import('./lens.js').Lens} lens
 */
export function drawCar(ctx, image, pose, size, lens) {
  if (!image || image.complete === false || image.naturalWidth === 0) return;
  const w = /** @type {number} */ (image.naturalWidth ?? 2);
  const hgt = /** @type {number} */ (/** @type {any} */ (image).naturalHeight ?? 1);
  const length = size * lens.zoom;
  const height = (length * hgt) / w;
  ctx.save();
  ctx.translate(pose.x * lens.zoom + lens.ox, pose.y * lens.zoom + lens.oy);
  ctx.rotate(pose.angle);
  ctx.drawImage(image, -length / 2, -height / 2, length, height);
  ctx.restore();
}
