// Mutation testing (`npm run mutate`, not part of `npm test`): Stryker changes the spline maths and
// the document/state code one small edit at a time and checks that some unit test fails for each.
// Report: reports/mutation/mutation.html. Sandboxes: .stryker-tmp/ (both git-ignored).
/** @type {import('@stryker-mutator/api/core').PartialStrykerOptions} */
export default {
  testRunner: 'vitest',
  // vitest.stryker.config.mjs is vite.config.js (which includes only tests/**/*.test.js, so never the
  // Playwright specs in tests/e2e) without tests/e2e, tests/docs and tests/scripts. `related` keeps
  // each run to the test files that import the mutated module. Not `testFiles`: with it, Stryker
  // 9.6 activates static mutants (module-level constants) only after the module has loaded, and
  // reports every one of them as survived (stryker-js#6144).
  vitest: { configFile: 'vitest.stryker.config.mjs', related: true },
  mutate: ['src/spline/**/*.js', 'src/state/**/*.js'],
  coverageAnalysis: 'perTest',
  // The machine has two cores and other people need one.
  concurrency: 1,
  reporters: ['clear-text', 'progress', 'html'],
  htmlReporter: { fileName: 'reports/mutation/mutation.html' },
  tempDirName: '.stryker-tmp',
  cleanTempDir: true,
};
