import { defineConfig } from '@playwright/test';
import { CHROMIUM_ARGS, findChromium } from './scripts/findChromium.mjs';

const executablePath = process.env.PLAYWRIGHT_CHROMIUM_PATH || findChromium()?.path;
const PORT = 4319;

export default defineConfig({
  testDir: 'tests/e2e',
  testMatch: '**/*.spec.js',
  fullyParallel: true,
  workers: 2,
  retries: 0,
  reporter: process.env.CI ? [['list']] : [['list']],
  timeout: 30000,
  // Baselines are reviewed files in the repository, one per test and name, not per platform.
  snapshotPathTemplate: 'tests/e2e/__screenshots__/{testFileName}/{arg}{ext}',
  expect: {
    // Stated threshold: a pixel counts as different past 0.2 in YIQ distance, and up to 0.5 %
    // of the pixels may differ (antialiasing of the same drawing across Chromium builds).
    toHaveScreenshot: { threshold: 0.2, maxDiffPixelRatio: 0.005, animations: 'disabled' },
  },
  use: {
    baseURL: `http://127.0.0.1:${PORT}`,
    viewport: { width: 1280, height: 720 },
    deviceScaleFactor: 1,
    locale: 'en-US',
    launchOptions: { executablePath, args: CHROMIUM_ARGS },
  },
  webServer: {
    // --bypass-lock: the tests may run while the developer has `npm start` open.
    command: `npx vite --host 127.0.0.1 --port ${PORT} --strictPort --bypass-lock`,
    url: `http://127.0.0.1:${PORT}`,
    reuseExistingServer: !process.env.CI,
    timeout: 60000,
  },
});
