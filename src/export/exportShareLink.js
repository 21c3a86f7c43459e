import { encodeShare } from '../state/share.js';

/**
 * The share link of the work: this page's address with the path in its hash (the points, τ,
 * grain, closed, ends and α; not the view nor the car). It is copied, not downloaded: it has no
 * file name.
 * @param {{ doc: import('../state/document.js').Doc, address: string }} work address: the page's, without its hash
 * @returns {{ mime: string, text: string }}
 */
export function exportShareLink({ doc, address }) {
  return { mime: 'text/uri-list', text: address + encodeShare(doc) };
}
