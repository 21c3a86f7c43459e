// node scripts/relink-report.mjs: after code moves, points every [`code`](../src/file#L<n>) link
// of the reports at the line that now holds that code (the nearest one to the old line).
// tests/docs/reports.test.js fails until this has been run and the result reviewed.
import { readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const docs = fileURLToPath(new URL('../docs/', import.meta.url));
for (const name of ['report.en.md', 'report.zh.md']) {
  const file = join(docs, name);
  const text = readFileSync(file, 'utf8').replace(/\[`([^`]+)`\]\((\.\.\/src\/[^)#]+)#L(\d+)\)/g, (link, code, src, line) => {
    const lines = readFileSync(join(docs, src), 'utf8').split('\n');
    const hits = lines.flatMap((l, i) => (l.includes(code) ? [i + 1] : []));
    if (hits.length === 0) {
      console.warn(`${name}: "${code}" is no longer in ${src}`);
      return link;
    }
    const best = hits.reduce((a, b) => (Math.abs(b - line) < Math.abs(a - line) ? b : a));
    return `[\`${code}\`](${src}#L${best})`;
  });
  writeFileSync(file, text);
}
