import { sampleSpline } from './spline/index.js';
import { examplePoints } from './state/examples.js';

// A first page: the example road drawn with the spline core. The editor replaces this.
const canvas = /** @type {HTMLCanvasElement} */ (document.getElementById('stage'));
const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d'));

function draw() {
  const rect = canvas.getBoundingClientRect();
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.round(rect.width * dpr);
  canvas.height = Math.round(rect.height * dpr);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  const { points } = examplePoints('road', rect.width, rect.height);
  const samples = sampleSpline(points);
  ctx.strokeStyle = '#1d4ed8';
  ctx.lineWidth = 3;
  ctx.beginPath();
  ctx.moveTo(samples[0], samples[1]);
  for (let i = 2; i < samples.length; i += 2) ctx.lineTo(samples[i], samples[i + 1]);
  ctx.stroke();
  ctx.fillStyle = '#dc2626';
  for (const p of points) ctx.fillRect(p.x - 4, p.y - 4, 8, 8);
}
draw();
window.addEventListener('resize', draw);
