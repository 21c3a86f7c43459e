// npm run build: dist/ for a web server, and dist/cardinal-path-studio.html, one self-contained
// file (scripts, styles and the car inlined) that opens from disk by double-click.
import { copyFileSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';

const root = fileURLToPath(new URL('..', import.meta.url));
const outDir = process.argv[2] ? resolve(process.argv[2]) : join(root, 'dist');

await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });

const single = mkdtempSync(join(tmpdir(), 'cps-single-'));
try {
  await build({
    root,
    logLevel: 'warn',
    // file:// pages cannot load module chunks or assets: everything goes into the one file.
    plugins: [viteSingleFile()],
    build: { outDir: single, emptyOutDir: true, assetsInlineLimit: Number.MAX_SAFE_INTEGER },
  });
  copyFileSync(join(single, 'index.html'), join(outDir, 'cardinal-path-studio.html'));
} finally {
  rmSync(single, { recursive: true, force: true });
}
console.log(`built ${outDir} and ${join(outDir, 'cardinal-path-studio.html')}`);
