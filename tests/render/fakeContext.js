/**
 * A recording stand-in for CanvasRenderingContext2D: every method call is logged with its
 * arguments and every property write with its value, so drawing code is tested in Node.
 * `props` are read as they are (a context's `canvas`, for example).
 * @param {Record<string, unknown>} [props]
 */
export function fakeContext(props = {}) {
  /** @type {[string, ...unknown[]][]} */
  const calls = [];
  const target = { calls, ...props };
  return new Proxy(target, {
    get(t, name) {
      if (name in t) return t[name];
      return (...args) => {
        calls.push([String(name), ...args]);
        // Text is measured as 6 px a character: enough for layout code to place things.
        if (name === 'measureText') return { width: 6 * String(args[0]).length };
      };
    },
    set(t, name, value) {
      calls.push([`set ${String(name)}`, value]);
      return true;
    },
  });
}

/** @param {[string, ...unknown[]][]} calls @param {string} name */
export const named = (calls, name) => calls.filter((c) => c[0] === name);
