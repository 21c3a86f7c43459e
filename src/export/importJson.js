import { deserialize } from '../state/document.js';
import { LIMITS } from '../state/limits.js';
import { UserError } from '../state/userError.js';

/**
 * A JSON file made by exportJson (or an autosave's format, any version the app reads: READS_VERSIONS) read back into work.
 * @param {Blob} file
 * @returns {Promise<{ doc: import('../state/document.js').Doc, view: import('../state/document.js').View }>}
 * @throws {Error} with a message for the user, naming what is wrong (the file, or the field)
 */
export async function importJson(file) {
  return deserialize(await readJsonFile(file));
}

/**
 * Refuses a file larger than any work or drawing the editor takes, before reading it.
 * @param {Blob} file @throws {UserError} 'file.tooLarge'
 */
export function refuseLarge(file) {
  if (file.size > LIMITS.maxImportBytes) {
    const size = (file.size / 1048576).toFixed(1);
    const limit = LIMITS.maxImportBytes / 1048576;
    throw new UserError('file.tooLarge', { size, limit }, `the file is ${size} MB, the limit is ${limit} MB`);
  }
}

/**
 * Reads a user's file as JSON, refusing what cannot be ours before parsing it.
 * @param {Blob} file
 * @returns {Promise<unknown>} the parsed value
 * @throws {Error} with a message for the user: too large, an image, not JSON
 */
export async function readJsonFile(file) {
  refuseLarge(file);
  const bytes = new Uint8Array(await file.slice(0, 8).arrayBuffer());
  if (bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47) {
    throw new UserError('file.isPng', {}, 'this is a PNG image, not a JSON file');
  }
  const text = await file.text();
  try {
    return JSON.parse(text);
  } catch (e) {
    // The parser's own words are English; where it names a position, that is said in any language.
    const detail = /** @type {Error} */ (e).message;
    const position = /position (\d+)/.exec(detail)?.[1];
    const error = position
      ? new UserError('file.notJsonAt', { position: Number(position) }, `the file is not valid JSON (${detail})`)
      : new UserError('file.notJson', {}, `the file is not valid JSON (${detail})`);
    error.cause = e;
    throw error;
  }
}
