// The single-file build inlines its script and style, which `script-src 'self'` would block:
// this rewrites the page's Content-Security-Policy to allow exactly those inline blocks by
// their SHA-256 hashes, and nothing else.
import { createHash } from 'node:crypto';

/**
 * @param {string} html the built page
 * @returns {string} the page with script-src and style-src listing the hashes of its inline blocks
 */
export function hashInlineBlocks(html) {
  const hashes = { script: [], style: [] };
  for (const [, tag, body] of html.matchAll(/<(script|style)\b[^>]*>([\s\S]*?)<\/\1>/g)) {
    if (body.trim() === '') continue;
    hashes[tag].push(`'sha256-${createHash('sha256').update(body, 'utf8').digest('base64')}'`);
  }
  const pattern = /(<meta\s+http-equiv="Content-Security-Policy"\s+content=")([^"]*)(")/;
  if (!pattern.test(html)) throw new Error('the page has no Content-Security-Policy meta tag to update');
  return html.replace(pattern, (_, open, policy, close) => {
    const updated = policy
      .replace(/script-src [^;]*/, `script-src ${hashes.script.join(' ') || "'none'"}`)
      .replace(/style-src [^;]*/, `style-src ${hashes.style.join(' ') || "'none'"}`);
    return open + updated + close;
  });
}
