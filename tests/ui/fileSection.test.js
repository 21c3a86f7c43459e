// @vitest-environment jsdom
import { describe, expect, it, vi } from 'vitest';
import { EXPORT_FORMATS } from '../../src/export/formats.js';
import { h } from '../../src/ui/dom.js';
import { fileSection } from '../../src/ui/fileSection.js';

const t = (/** @type {string} */ key) => `«${key}»`;
/** The panel's button (src/ui/panel.js): data-action is the key, the text is t(key) unless given. */
const button = (/** @type {string} */ key, /** @type {() => void} */ handler, attrs = {}) => {
  const b = h('button', { type: 'button', 'data-action': key, text: t(key), ...attrs });
  b.addEventListener('click', handler);
  return b;
};

function build() {
  const on = { exportAs: vi.fn(), importFile: vi.fn() };
  const section = fileSection(t, /** @type {any} */ (on), button, String);
  document.body.replaceChildren(section.element);
  return { on, section, row: /** @type {HTMLElement} */ (section.element.querySelector('.row')) };
}

describe('fileSection', () => {
  it("builds one control per row of EXPORT_FORMATS that is the document's, an import or the link, in its order, then the dialog's", () => {
    const { row } = build();
    const controls = [...row.children].filter((el) => el.tagName !== 'INPUT');
    expect(controls.map((el) => el.getAttribute('data-action') ?? `label:${el.getAttribute('for')}`)).toEqual([
      'export.json',
      'export.svg',
      'export.png',
      'label:import-file',
      'share',
      'importPath.open',
      'exportDialog.open',
    ]);
    const here = EXPORT_FORMATS.filter((r) => r.kind === 'import' || r.group === 'document' || r.group === 'link');
    expect(controls.map((el) => el.textContent)).toEqual([
      ...here.map((r) => `«${r.label}»`),
      '«importPath.open»',
      '«exportDialog.open»',
    ]);
    expect(controls.slice(-2).map((b) => b.getAttribute('aria-haspopup'))).toEqual(['dialog', 'dialog']);
  });

  it('calls exportAs with the row key of the button clicked', () => {
    const { on, row } = build();
    for (const key of ['export.json', 'export.svg', 'export.png', 'share']) {
      /** @type {HTMLButtonElement} */ (row.querySelector(`[data-action="${key}"]`)).click();
    }
    expect(on.exportAs.mock.calls).toEqual([['export.json'], ['export.svg'], ['export.png'], ['share']]);
  });

  it('has a file picker for the import: its label is the Tab stop, the input is hidden and out of the Tab order', () => {
    const { on } = build();
    const input = /** @type {HTMLInputElement} */ (document.getElementById('import-file'));
    expect(input.type).toBe('file');
    expect(input.accept).toBe('application/json,.json');
    expect(input.tabIndex).toBe(-1);
    expect(document.querySelector('label[for="import-file"]')?.getAttribute('tabindex')).toBe('0');
    const file = new File(['{}'], 'a.json', { type: 'application/json' });
    Object.defineProperty(input, 'files', { value: [file], configurable: true });
    input.dispatchEvent(new Event('change'));
    expect(on.importFile).toHaveBeenCalledWith(file, 'import.json');
  });

  it('shows a link to copy by hand, and hides it again', () => {
    const { section } = build();
    const field = /** @type {HTMLInputElement} */ (document.getElementById('share-link'));
    section.showShareLink('http://x/#path=abc');
    expect(field.value).toBe('http://x/#path=abc');
    expect(/** @type {HTMLElement} */ (field.parentElement).hidden).toBe(false);
    section.showShareLink('');
    expect(/** @type {HTMLElement} */ (field.parentElement).hidden).toBe(true);
  });
});
