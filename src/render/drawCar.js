/**
 * The car at its pose, rotated about its centre. Nothing is drawn until the image has loaded.
 * @param {CanvasRenderingContext2D} ctx
 * @param {CanvasImageSource & { complete?: boolean, naturalWidth?: number } | null} image
 * @param {{ x: number, y: number, angle: number }} pose CSS px, radians
 * @param {number} length car length in CSS px; the height follows the image's aspect ratio
 */
export function drawCar(ctx, image, pose, length) {
  if (!image || image.complete === false || image.naturalWidth === 0) return;
  const w = /** @type {number} */ (image.naturalWidth ?? 2);
  const hgt = /** @type {number} */ (/** @type {any} */ (image).naturalHeight ?? 1);
  const height = (length * hgt) / w;
  ctx.save();
  ctx.translate(pose.x, pose.y);
  ctx.rotate(pose.angle);
  ctx.drawImage(image, -length / 2, -height / 2, length, height);
  ctx.restore();
}
