// @vitest-environment jsdom
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { UserError } from '../../src/state/userError.js';
import { createImportDialog } from '../../src/ui/importDialog.js';

const t = (/** @type {string} */ key, /** @type {Record<string, unknown>} */ vars = {}) =>
  `«${key}»${Object.keys(vars).length ? JSON.stringify(vars) : ''}`;

/** A fit that says what it was made from. */
const fitOf = (d, tolerance) => ({
  points: [
    { x: 0, y: 0 },
    { x: d.length, y: tolerance },
  ],
  closed: false,
  knots: 2,
  maxDeviation: tolerance / 2,
  subpaths: d.includes('M', 1) ? 2 : 1,
});

function build() {
  const on = {
    // In steps, as importPathSteps: a refusal comes on the first step.
    fitSteps: vi.fn(function* (d, { tolerance }) {
      if (d.includes('X')) throw new UserError('import.badCommand', { at: d.indexOf('X') + 1, command: 'X' }, 'bad');
      yield;
      yield;
      return fitOf(d, tolerance);
    }),
    readSvg: vi.fn(async (file) => {
      if (file.name === 'broken.svg') throw new UserError('import.notSvg', {}, 'not svg');
      return [
        { label: '#a', d: 'M 0 0 L 10 0', tag: 'path' },
        { label: 'circle 1', d: 'M 0 0 A 5 5 0 1 0 10 0', tag: 'circle' },
      ];
    }),
    applyFit: vi.fn(),
    curve: () => ({ tension: 0.5, ends: 'reflect', alpha: 0 }),
  };
  const dialog = createImportDialog(t, on);
  document.body.replaceChildren(dialog.element);
  const q = (/** @type {string} */ s) => /** @type {any} */ (dialog.element.querySelector(s));
  const ui = {
    text: q('#import-d'),
    tolerance: q('#import-tolerance'),
    result: q('#import-result'),
    apply: q('[data-action="import.apply"]'),
    shape: q('#import-shape'),
    shapeRow: q('#import-shape').parentElement,
  };
  const type = (/** @type {HTMLInputElement} */ el, /** @type {string} */ value) => {
    el.value = value;
    el.dispatchEvent(new Event('input'));
  };
  return { dialog, on, ui, type };
}

describe('the import dialog', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    // jsdom has no 2D context; the preview is drawn in the browser tests.
    vi.spyOn(HTMLCanvasElement.prototype, 'getContext').mockReturnValue(null);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.restoreAllMocks();
  });

  it('asks for a file or a path when empty, and offers nothing to import', async () => {
    const { dialog, ui } = build();
    await dialog.open();
    await vi.runAllTimersAsync();
    expect(ui.result.textContent).toBe('«importPath.empty»');
    expect(ui.apply.disabled).toBe(true);
  });

  it('fits pasted path data once typing settles, says how many knots and how far, and imports that fit', async () => {
    const { dialog, on, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    expect(on.fitSteps).not.toHaveBeenCalled();
    await vi.runAllTimersAsync();
    expect(on.fitSteps).toHaveBeenLastCalledWith('M 0 0 L 100 0', { tolerance: 1 });
    expect(ui.result.textContent).toBe('«importPath.result»{"knots":2,"deviation":"0.50"}');
    expect(ui.apply.disabled).toBe(false);
    ui.apply.click();
    expect(on.applyFit).toHaveBeenCalledWith(fitOf('M 0 0 L 100 0', 1), 'path', { name: '', tolerance: 1 });
  });

  it('never imports the fit of text that has changed since: Import waits for the new fit', async () => {
    const { dialog, on, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    await vi.runAllTimersAsync();
    type(ui.text, 'M 0 0 L 100 0 L 200 50');
    expect(ui.apply.disabled).toBe(true);
    ui.apply.click();
    expect(on.applyFit).not.toHaveBeenCalled();
    type(ui.tolerance, '4');
    ui.tolerance.dispatchEvent(new Event('change'));
    await vi.runAllTimersAsync();
    ui.apply.click();
    expect(on.applyFit).toHaveBeenCalledWith(fitOf('M 0 0 L 100 0 L 200 50', 4), 'path', { name: '', tolerance: 4 });
  });

  it('keeps the fit when a field is left as it was (leaving the tolerance for Import is not a change)', async () => {
    const { dialog, on, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    await vi.runAllTimersAsync();
    const calls = on.fitSteps.mock.calls.length;
    ui.tolerance.dispatchEvent(new Event('change'));
    type(ui.text, 'M 0 0 L 100 0');
    expect(ui.apply.disabled).toBe(false);
    await vi.runAllTimersAsync();
    expect(on.fitSteps).toHaveBeenCalledTimes(calls);
    ui.apply.click();
    expect(on.applyFit).toHaveBeenCalledTimes(1);
  });

  it('shows a refusal in its words and offers nothing to import', async () => {
    const { dialog, on, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 10 10 L 20 30 X 30');
    await vi.runAllTimersAsync();
    expect(ui.result.textContent).toBe(
      '«importPath.failed»{"reason":"«error.import.badCommand»{\\"at\\":17,\\"command\\":\\"X\\"}"}',
    );
    expect(ui.apply.disabled).toBe(true);
    ui.apply.click();
    expect(on.applyFit).not.toHaveBeenCalled();
  });

  it('says when only the first of several subpaths is taken', async () => {
    const { dialog, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 0 0 L 1 1 M 5 5 L 6 6');
    await vi.runAllTimersAsync();
    expect(ui.result.textContent).toContain('«importPath.subpaths»{"count":2}');
  });

  it('offers a file’s shapes to choose from, and names the file and the shape it imported', async () => {
    const { dialog, on, ui } = build();
    const opened = dialog.open(new File(['<svg/>'], 'art.svg', { type: 'image/svg+xml' }));
    await vi.runAllTimersAsync();
    await opened;
    expect(ui.shapeRow.hidden).toBe(false);
    expect([...ui.shape.options].map((o) => o.textContent)).toEqual(['#a — M 0 0 L 10 0', 'circle 1 — M 0 0 A 5 5 0 1 0 10 0']);
    expect(ui.text.value).toBe('M 0 0 L 10 0');
    ui.shape.value = '1';
    ui.shape.dispatchEvent(new Event('change'));
    expect(ui.text.value).toBe('M 0 0 A 5 5 0 1 0 10 0');
    await vi.runAllTimersAsync();
    ui.apply.click();
    expect(on.applyFit).toHaveBeenCalledWith(expect.anything(), 'path', { name: 'art.svg circle 1', tolerance: 1 });
  });

  it('names an import "path data" once the file’s path has been edited, or after a file that failed', async () => {
    const { dialog, on, ui, type } = build();
    let opened = dialog.open(new File(['<svg/>'], 'art.svg', { type: 'image/svg+xml' }));
    await vi.runAllTimersAsync();
    await opened;
    expect(document.activeElement).toBe(ui.apply);
    type(ui.text, 'M 0 0 C 100 -100 200 100 300 0');
    await vi.runAllTimersAsync();
    ui.apply.click();
    expect(on.applyFit).toHaveBeenLastCalledWith(expect.anything(), 'path', { name: '', tolerance: 1 });
    opened = dialog.open(new File(['{}'], 'broken.svg'));
    await vi.runAllTimersAsync();
    await opened;
    expect(ui.shapeRow.hidden).toBe(true);
    ui.tolerance.value = '2';
    ui.tolerance.dispatchEvent(new Event('change'));
    await vi.runAllTimersAsync();
    ui.apply.click();
    expect(on.applyFit).toHaveBeenLastCalledWith(expect.anything(), 'path', { name: '', tolerance: 2 });
  });

  it('says so when the fit could not keep within the tolerance', async () => {
    const { dialog, on, ui, type } = build();
    on.fitSteps.mockImplementation(function* (d, { tolerance }) {
      yield;
      return { ...fitOf(d, tolerance), maxDeviation: 7.5 };
    });
    await dialog.open();
    type(ui.text, 'M 0 0 L 200 0 L 200 200 Z');
    await vi.runAllTimersAsync();
    expect(ui.result.textContent).toBe('«importPath.result»{"knots":2,"deviation":"7.50"} «importPath.over»');
  });

  it('gives up a fit under way when the dialog closes: nothing is shown or kept from it', async () => {
    const { dialog, on, ui, type } = build();
    // A long fit: far more steps than one slice takes (each look at the clock finds 1 ms gone).
    let now = 0;
    vi.spyOn(performance, 'now').mockImplementation(() => (now += 1));
    on.fitSteps.mockImplementation(function* (d, { tolerance }) {
      for (let i = 0; i < 2000; i++) yield;
      return fitOf(d, tolerance);
    });
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    await vi.advanceTimersByTimeAsync(260);
    expect(ui.result.textContent).toMatch(/^«importPath.fittingFor»/);
    dialog.element.dispatchEvent(new Event('close'));
    await vi.runAllTimersAsync();
    expect(ui.result.textContent).toMatch(/^«importPath.fitting/);
    expect(ui.apply.disabled).toBe(true);
  });

  it('says why a file cannot be read, and keeps what was there', async () => {
    const { dialog, ui, type } = build();
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    await vi.runAllTimersAsync();
    const opened = dialog.open(new File(['{}'], 'broken.svg'));
    await vi.runAllTimersAsync();
    await opened;
    expect(ui.result.textContent).toBe('«importPath.failed»{"reason":"«error.import.notSvg»"}');
    expect(ui.text.value).toBe('M 0 0 L 100 0');
    expect(ui.apply.disabled).toBe(true);
  });

  it('keeps the dialog open with the reason when the work refuses the fit (too many knots)', async () => {
    const { dialog, on, ui, type } = build();
    on.applyFit.mockImplementation(() => {
      throw new UserError('points.tooMany', { count: 20001, limit: 20000 }, 'too many');
    });
    await dialog.open();
    type(ui.text, 'M 0 0 L 100 0');
    await vi.runAllTimersAsync();
    ui.apply.click();
    expect(ui.result.textContent).toBe(
      '«importPath.failed»{"reason":"«error.points.tooMany»{\\"count\\":20001,\\"limit\\":20000}"}',
    );
  });
});
