import { serialize } from '../state/document.js';

/**
 * The work as a JSON file: the saved form (format, version, points, settings, view), indented
 * so that a person can read and diff it. It opens again through importJson.
 * @param {{ doc: import('../state/document.js').Doc, view: import('../state/document.js').View }} work
 * @returns {{ filename: string, mime: string, text: string }}
 */
export function exportJson({ doc, view }) {
  return { filename: 'cardinal-path.json', mime: 'application/json', text: JSON.stringify(serialize(doc, view), null, 2) };
}
