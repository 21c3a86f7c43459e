import { LIMITS } from '../state/limits.js';

/**
 * Offers a Blob as a download.
 * @param {string} name file name @param {Blob} blob
 */
export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/**
 * Reads a user's file as JSON, refusing what cannot be ours before parsing it.
 * @param {Blob & { name?: string }} file
 * @returns {Promise<unknown>} the parsed value
 * @throws {Error} with a message for the user: too large, an image, not JSON
 */
export async function readJsonFile(file) {
  if (file.size > LIMITS.maxImportBytes) {
    throw new Error(`the file is ${(file.size / 1048576).toFixed(1)} MB, the limit is ${LIMITS.maxImportBytes / 1048576} MB`);
  }
  const bytes = new Uint8Array(await file.slice(0, 8).arrayBuffer());
  if (bytes[0] === 0x89 && bytes[1] === 0x50 && bytes[2] === 0x4e && bytes[3] === 0x47) {
    throw new Error('this is a PNG image, not a JSON file');
  }
  const text = await file.text();
  try {
    return JSON.parse(text);
  } catch (e) {
    throw new Error(`the file is not valid JSON (${/** @type {Error} */ (e).message})`, { cause: e });
  }
}
