// npm run build: dist/ for a web server, and dist/cardinal-path-studio.html, one self-contained
// file (scripts, styles and the car inlined) that opens from disk by double-click.
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { build } from 'vite';
import { viteSingleFile } from 'vite-plugin-singlefile';
import { hashInlineBlocks } from './csp.mjs';

const root = fileURLToPath(new URL('..', import.meta.url));
const outDir = process.argv[2] ? resolve(process.argv[2]) : join(root, 'dist');

await build({ root, logLevel: 'warn', build: { outDir, emptyOutDir: true } });

const single = mkdtempSync(join(tmpdir(), 'cps-single-'));
try {
  await build({
    root,
    // 'error': the plugin warns that the CSP forbids the inlined blocks, which hashInlineBlocks
    // then allows by hash.
    logLevel: 'error',
    // file:// pages cannot load module chunks or assets: everything goes into the one file.
    plugins: [viteSingleFile()],
    build: { outDir: single, emptyOutDir: true, assetsInlineLimit: Number.MAX_SAFE_INTEGER },
  });
  const html = readFileSync(join(single, 'index.html'), 'utf8');
  writeFileSync(join(outDir, 'cardinal-path-studio.html'), hashInlineBlocks(html));
} finally {
  rmSync(single, { recursive: true, force: true });
}
console.log(`built ${outDir} and ${join(outDir, 'cardinal-path-studio.html')}`);
