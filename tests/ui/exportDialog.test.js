// @vitest-environment jsdom
import { describe, expect, it, vi } from 'vitest';
import { EXPORT_FORMATS } from '../../src/export/formats.js';
import { createExportDialog } from '../../src/ui/exportDialog.js';

const t = (/** @type {string} */ key, /** @type {Record<string, unknown>} */ vars = {}) =>
  `«${key}»${Object.keys(vars).length ? JSON.stringify(vars) : ''}`;

/** A dialog whose files say what they were made from. */
function build({ copies = true } = {}) {
  const on = {
    makeFile: vi.fn(async (name, options = {}) => {
      if (options.fps === 0) throw new Error('fps must be a number in [1, 240], got 0');
      if (name === 'png') return { filename: 'f.png', mime: 'image/png', bytes: new Blob(['png']) };
      return { filename: `f.${name}`, mime: 'text/plain', text: `${name} ${JSON.stringify(options)}` };
    }),
    download: vi.fn(),
    copyText: vi.fn(async () => copies),
    codeVerdict: vi.fn((name) =>
      name === 'three' ? { exact: false, reasons: ['libraries.why.oneTension'] } : { exact: true, reasons: [] },
    ),
  };
  const dialog = createExportDialog(/** @type {any} */ (t), on);
  document.body.replaceChildren(dialog.element);
  const $ = (/** @type {string} */ s) => /** @type {HTMLElement} */ (dialog.element.querySelector(s));
  const choose = async (/** @type {string} */ name) => {
    const select = /** @type {HTMLSelectElement} */ ($('#export-format'));
    select.value = name;
    select.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-code').textContent).toMatch(new RegExp(`^${name} `)));
  };
  return { on, dialog, $, choose };
}

describe('the export dialog', () => {
  it('lists every export, grouped: the motion, the frames, the code, the work, the link', () => {
    const { $ } = build();
    const groups = [...$('#export-format').querySelectorAll('optgroup')].map((g) => [
      g.label,
      [...g.querySelectorAll('option')].map((o) => o.value),
    ]);
    expect(groups).toEqual([
      ['«exportDialog.group.motion»', ['css', 'waapi', 'svg-smil', 'gsap', 'anime', 'lottie']],
      ['«exportDialog.group.frames»', ['csv', 'json-frames']],
      ['«exportDialog.group.code»', ['d3', 'three', 'cardinal-spline-js']],
      ['«exportDialog.group.document»', ['json', 'svg', 'png']],
      ['«exportDialog.group.link»', ['share']],
    ]);
    const labels = [...$('#export-format').querySelectorAll('option')].map((o) => o.textContent);
    const row = (name) => EXPORT_FORMATS.find((r) => 'name' in r && r.name === name);
    expect(labels[0]).toBe(`«${row('css')?.label}»`);
  });

  it("shows the chosen format's text, made with its options: a page, or a snippet for a selector", async () => {
    const { on, dialog, $, choose } = build();
    await dialog.open();
    expect($('#export-code').textContent).toBe('css {"page":true,"responsive":false}');
    const page = /** @type {HTMLInputElement} */ ($('#export-option-page'));
    page.checked = false;
    page.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-code').textContent).toBe('css {"page":false,"selector":".car"}'));
    expect($('#export-option-responsive')).toBeNull();
    const selector = /** @type {HTMLInputElement} */ ($('#export-option-selector'));
    selector.value = '#hero';
    selector.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-code').textContent).toBe('css {"page":false,"selector":"#hero"}'));
    // An animated SVG is always itself: no page or snippet, but it can scale to its container.
    await choose('svg-smil');
    expect($('#export-option-page')).toBeNull();
    expect($('#export-option-responsive')).not.toBeNull();
    await choose('csv');
    expect($('#export-code').textContent).toBe('csv {"fps":60}');
    expect($('#export-option-page')).toBeNull();
    await choose('three');
    expect(on.makeFile).toHaveBeenLastCalledWith('three', {});
    // Why the library's curve is not this one, in the page's words.
    expect($('#export-note').textContent).toBe('«exportDialog.notExact»{"reasons":"«libraries.why.oneTension»"}');
    await choose('d3');
    expect($('#export-note').textContent).toBe('«exportDialog.exact»');
  });

  it('holds no file when an option is refused, and says why: nothing of another format to copy or save', async () => {
    const { on, dialog, $, choose } = build();
    await dialog.open();
    await choose('csv');
    const fps = /** @type {HTMLInputElement} */ ($('#export-option-fps'));
    fps.focus();
    fps.value = '0';
    fps.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-note').textContent).toContain('«exportDialog.failed»'));
    expect($('#export-note').textContent).toContain('fps must be');
    expect($('#export-code').textContent).toBe('');
    expect(/** @type {HTMLButtonElement} */ ($('[data-action="export.copy"]')).disabled).toBe(true);
    expect(/** @type {HTMLButtonElement} */ ($('[data-action="export.download"]')).disabled).toBe(true);
    $('[data-action="export.download"]').click();
    expect(on.download).not.toHaveBeenCalled();
    // The field that was changed keeps the focus, made again with the others.
    expect(document.activeElement?.id).toBe('export-option-fps');
    fps.value = '30';
    /** @type {HTMLInputElement} */ ($('#export-option-fps')).value = '30';
    $('#export-option-fps').dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-code').textContent).toBe('csv {"fps":30}'));
  });

  it('copies the text, or selects it to copy by hand when the clipboard refuses; downloads the file', async () => {
    const copied = build();
    await copied.dialog.open();
    copied.$('[data-action="export.copy"]').click();
    await vi.waitFor(() => expect(copied.$('#export-note').textContent).toBe('«exportDialog.copied»'));
    expect(copied.on.copyText).toHaveBeenCalledWith('css {"page":true,"responsive":false}');
    copied.$('[data-action="export.download"]').click();
    expect(copied.on.download).toHaveBeenCalledWith({
      filename: 'f.css',
      mime: 'text/plain',
      text: 'css {"page":true,"responsive":false}',
    });

    const refused = build({ copies: false });
    await refused.dialog.open();
    refused.$('[data-action="export.copy"]').click();
    await vi.waitFor(() => expect(refused.$('#export-note').textContent).toBe('«exportDialog.copyByHand»'));
    expect(document.getSelection()?.getRangeAt(0).toString()).toBe('css {"page":true,"responsive":false}');
    expect(document.activeElement).toBe(refused.$('#export-code'));
  });

  it('shows a picture as a picture: no text to copy, a download', async () => {
    URL.createObjectURL = vi.fn(() => 'blob:picture');
    URL.revokeObjectURL = vi.fn();
    const { on, dialog, $ } = build();
    await dialog.open();
    const select = /** @type {HTMLSelectElement} */ ($('#export-format'));
    select.value = 'png';
    select.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect(/** @type {HTMLImageElement} */ ($('#export-picture')).hidden).toBe(false));
    expect($('#export-picture').getAttribute('src')).toBe('blob:picture');
    expect($('#export-code').hidden).toBe(true);
    expect(/** @type {HTMLButtonElement} */ ($('[data-action="export.copy"]')).disabled).toBe(true);
    $('[data-action="export.download"]').click();
    expect(on.download.mock.calls.at(-1)?.[0].filename).toBe('f.png');
    // Back to text: the picture goes, its address let go.
    select.value = 'json';
    select.dispatchEvent(new Event('change'));
    await vi.waitFor(() => expect($('#export-code').hidden).toBe(false));
    expect(/** @type {HTMLImageElement} */ ($('#export-picture')).hidden).toBe(true);
    expect(URL.revokeObjectURL).toHaveBeenCalledWith('blob:picture');
  });
});
