// Debian's headless Chromium, driven by playwright-core, with the flags this
// machine needs (no background networking: its closed network refuses those
// connections), in a fresh profile directory. Shared by the browser tests
// (tests/browser/launch.mjs) and scripts/first-figure.mjs.
import { chromium } from 'playwright-core';

export const CHROMIUM = process.env.CHROMIUM ?? '/usr/bin/chromium';

/** A persistent context on `profile` (a fresh directory). */
export function launchChromium(profile, { viewport = { width: 1100, height: 900 }, deviceScaleFactor = 2, hasTouch = false, isMobile = false } = {}) {
  return chromium.launchPersistentContext(profile, {
    executablePath: CHROMIUM,
    headless: true,
    args: [
      '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
      '--disable-background-networking', '--disable-component-update', '--disable-sync',
    ],
    viewport,
    deviceScaleFactor,
    hasTouch,
    isMobile,
  });
}
