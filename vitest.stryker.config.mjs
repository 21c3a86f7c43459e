// The Vitest config Stryker runs (stryker.config.mjs): the project's own (vite.config.js), minus the
// test files that do not test src/ or cannot run on instrumented code. tests/e2e holds Playwright
// specs (*.spec.js), which vite.config.js never includes; it is excluded here as well so that a
// Playwright file named *.test.js could never end up in a mutation run. tests/docs checks that the
// reports quote src/ lines verbatim, which instrumented code no longer does; tests/scripts installs
// packages, and tests/package packs the project and type-checks a consumer (no mutant shows there).
import { configDefaults, defineConfig, mergeConfig } from 'vitest/config';
import base from './vite.config.js';

export default mergeConfig(
  base,
  defineConfig({
    test: { exclude: [...configDefaults.exclude, 'tests/e2e/**', 'tests/docs/**', 'tests/scripts/**', 'tests/package/**'] },
  }),
);
