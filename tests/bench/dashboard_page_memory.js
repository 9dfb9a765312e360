// For tests/bench/dashboard_cost.sh: opens the live dashboard of the run in
// RUN_DIR (its address from RUN_DIR/dashboard/address) in Debian's headless
// chromium as soon as it serves, waits for the mission's end on the page, and
// prints one JSON line: events streamed after the snapshot, the page's JS heap
// (Chrome DevTools Performance metrics), its DOM nodes, the state's size and
// the milliseconds from opening the page to its showing the mission over
// (polled every 200 ms).
// Usage: node dashboard_page_memory.js RUN_DIR   (playwright-core from NODE_PATH)
'use strict';
const { chromium } = require('playwright-core');
const fs = require('fs');
const os = require('os');
const path = require('path');

const runDir = process.argv[2];
const sleep = ms => new Promise(r => setTimeout(r, ms));

(async () => {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'covernet-bench-chromium-'));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium', headless: true, viewport: { width: 1280, height: 860 },
    args: ['--no-sandbox', '--disable-gpu', '--no-first-run', '--disable-background-networking'],
  });
  try {
    const page = context.pages()[0] || await context.newPage();
    // The browser first, then the address: chromium's start on a loaded
    // machine can take longer than a short mission's start-up.
    const addressFile = path.join(runDir, 'dashboard', 'address');
    for (let i = 0; !fs.existsSync(addressFile) || !fs.readFileSync(addressFile, 'utf8').trim(); ++i) {
      if (i > 6000) throw new Error('the ground station never wrote ' + addressFile);
      await sleep(50);
    }
    const opened = Date.now();
    await page.goto(fs.readFileSync(addressFile, 'utf8').trim());
    // The end event, or the run folder's summary (the station closed before the page saw the end).
    const summary = path.join(runDir, 'summary.json');
    for (let gone = 0; ; await sleep(200)) {
      // A replay (dashboard_replay_cost.sh) has the whole mission once it says "replay".
      if (await page.evaluate(() => ['over', 'replay'].includes(document.body.dataset.status))) break;
      if (fs.existsSync(summary) && ++gone > 100) throw new Error('the mission ended but the page never saw its end');
    }
    const ready_ms = Date.now() - opened;
    await sleep(500);
    const cdp = await context.newCDPSession(page);
    await cdp.send('Performance.enable');
    const { metrics } = await cdp.send('Performance.getMetrics');
    const m = Object.fromEntries(metrics.map(x => [x.name, x.value]));
    const page_numbers = await page.evaluate(() => ({
      streamed: Number(document.body.dataset.streamed || 0),
      state_bytes: JSON.stringify(state).length,
    }));
    console.log(JSON.stringify({ heap_used: m.JSHeapUsedSize, heap_total: m.JSHeapTotalSize, nodes: m.Nodes,
                                 ready_ms, ...page_numbers }));
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
})().catch(e => { console.error(e.stack); process.exit(1); });
