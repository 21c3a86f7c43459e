// @vitest-environment jsdom
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { decodeShare } from '../../src/state/share.js';
import { makeDoc } from '../../src/state/document.js';
import { createStore } from '../../src/state/store.js';
import { createFileActions } from '../../src/ui/fileActions.js';

const POINTS = [
  { x: 10, y: 10 },
  { x: 100, y: 80 },
  { x: 200, y: 20 },
];
const flush = () => new Promise((resolve) => setTimeout(resolve, 0));

/** @param {{ writeText?: (text: string) => Promise<void> }} [clipboard] */
function setup(clipboard) {
  const store = createStore({ doc: makeDoc(POINTS, { tension: 0.25 }) });
  const said = [];
  const byHand = [];
  const work = { replace: vi.fn() };
  const win = { location: { href: 'http://127.0.0.1:4319/?lang=en#path=old' }, navigator: { clipboard } };
  const canvas = { toBlob: (/** @type {(b: Blob) => void} */ cb) => cb(new Blob(['png'], { type: 'image/png' })) };
  const files = createFileActions({
    win: /** @type {any} */ (win),
    page: document,
    store,
    canvas: /** @type {any} */ (canvas),
    size: () => ({ width: 400, height: 300 }),
    work: /** @type {any} */ (work),
    notify: (text) => said.push(text),
    t: (key, vars) => (vars ? `${key} ${JSON.stringify(vars)}` : key),
    showByHand: (url) => byHand.push(url),
  });
  return { files, work, said, byHand };
}

describe('createFileActions', () => {
  /** @type {{ name: string, blob: Blob }[]} */
  let downloads;
  beforeEach(() => {
    downloads = [];
    const blobs = new Map();
    URL.createObjectURL = vi.fn((blob) => {
      blobs.set(`blob:${blobs.size}`, blob);
      return `blob:${blobs.size - 1}`;
    });
    URL.revokeObjectURL = vi.fn();
    vi.spyOn(HTMLAnchorElement.prototype, 'click').mockImplementation(function () {
      downloads.push({ name: this.download, blob: blobs.get(this.getAttribute('href')) });
    });
  });
  afterEach(() => vi.restoreAllMocks());

  it('downloads JSON, SVG and PNG files made from the current work, leaving no link in the page', async () => {
    const { files } = setup();
    files.exportAs('export.json');
    files.exportAs('export.svg');
    files.exportAs('export.png');
    await flush();
    expect(downloads.map((d) => [d.name, d.blob.type])).toEqual([
      ['cardinal-path.json', 'application/json'],
      ['cardinal-path.svg', 'image/svg+xml'],
      ['cardinal-path.png', 'image/png'],
    ]);
    expect(JSON.parse(await downloads[0].blob.text())).toMatchObject({ tension: 0.25, points: POINTS });
    expect(await downloads[1].blob.text()).toContain('width="400" height="300"');
    expect(document.querySelectorAll('a')).toHaveLength(0);
  });

  it("copies the share link of this page's address (its own hash dropped)", async () => {
    const writeText = vi.fn(() => Promise.resolve());
    const { files, said, byHand } = setup({ writeText });
    files.exportAs('share');
    await flush();
    const url = writeText.mock.calls[0][0];
    expect(url.startsWith('http://127.0.0.1:4319/?lang=en#path=')).toBe(true);
    expect(decodeShare(new URL(url).hash)?.tension).toBe(0.25);
    expect(said).toEqual(['status.linkCopied']);
    expect(byHand).toEqual(['']);
    expect(downloads).toEqual([]);
  });

  it('shows the link to copy by hand when the clipboard refuses it, or is missing', async () => {
    for (const clipboard of [{ writeText: () => Promise.reject(new Error('denied')) }, undefined]) {
      const { files, said, byHand } = setup(clipboard);
      files.exportAs('share');
      await flush();
      expect(byHand).toHaveLength(2);
      expect(byHand[1]).toMatch(/#path=/);
      expect(said).toEqual(['status.linkReady']);
    }
  });

  it('ignores a key that is no export', async () => {
    const { files } = setup();
    files.exportAs('import.json');
    files.exportAs('nothing');
    await flush();
    expect(downloads).toEqual([]);
  });

  it("imports a file as an undoable replacement named after the file, or says why it can't", async () => {
    const { files, work, said } = setup();
    const text = JSON.stringify({ format: 'cardinal-path-studio', version: 2, points: POINTS, tension: 0.4 });
    await files.importFile(new File([text], 'mine.json'));
    expect(work.replace).toHaveBeenCalledTimes(1);
    const [doc, reason, vars, view] = work.replace.mock.calls[0];
    expect([doc.tension, reason, vars]).toEqual([0.4, 'import', { name: 'mine.json' }]);
    expect(view).toBeDefined();
    await files.importFile(new File(['{"format":'], 'broken.json'));
    expect(work.replace).toHaveBeenCalledTimes(1);
    expect(said).toHaveLength(1);
    expect(said[0]).toMatch(/^status\.importFailed /);
  });
});
