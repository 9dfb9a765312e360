// End-to-end: a short mission over DDS, watched in Debian's headless chromium.
// Usage: node dashboard.e2e.js BIN_DIR SCENARIO OUT_DIR
// Area scenario: checks that the page's MSCR and counters equal the run's
// summary.json, that the map shows every agent, that replay serves the same
// final state and its slider goes back in time. Scatter scenario (`kind:
// scatter`): the page's drops (landings, delta, cumulative delta) equal
// scatter_run.csv and summary.json, the map shows every drone, every
// candidate and every landing, and replay's slider goes back in time.
// Ropeway scenario (`kind: ropeway`): the page's H1..H5, C_u per point,
// observations and counters equal coverage.json and summary.json, the map
// shows every rope's camera and marks the dead ones, and replay's slider goes
// back in time. Saves screenshots into OUT_DIR.
'use strict';
const { chromium } = require('playwright-core');
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const [binDir, scenario, outDir] = process.argv.slice(2);
if (!outDir) { console.error('usage: dashboard.e2e.js BIN_DIR SCENARIO OUT_DIR'); process.exit(2); }
const runDir = path.join(outDir, 'run');
const sleep = ms => new Promise(r => setTimeout(r, ms));
let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures++;
}

async function waitFor(what, fn, ms = 60000) {
  const end = Date.now() + ms;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error('timed out waiting for ' + what);
    await sleep(100);
  }
}

function exited(child) {
  return new Promise(resolve => child.on('exit', (code, signal) => resolve(code === null ? signal : code)));
}

const scatter = /^kind:\s*scatter\b/m.test(fs.readFileSync(scenario, 'utf8'));
const ropeway = /^kind:\s*ropeway\b/m.test(fs.readFileSync(scenario, 'utf8'));

async function scatterNumbers(page) {
  return page.evaluate(() => ({
    mission: document.body.dataset.mission,
    delta: Number(document.getElementById('scatter-delta').dataset.value),
    drops: Number(document.getElementById('scatter-drops').dataset.value),
    rows: [...document.querySelectorAll('#drop-table tr.drop-row')].map(r => ({
      sensor: Number(r.dataset.sensor), x: Number(r.dataset.landedX), y: Number(r.dataset.landedY),
      delta: Number(r.dataset.delta), cumulative: Number(r.dataset.cumulative) })),
    drones: document.querySelectorAll('#scatter-map g.agent[data-role="uav"]').length,
    candidates: document.querySelectorAll('#scatter-map circle.candidate').length,
    landings: document.querySelectorAll('#scatter-map g.landing').length,
    areaShown: document.getElementById('map').getClientRects().length > 0,
  }));
}

function readCsv(file) {
  const [head, ...lines] = fs.readFileSync(file, 'utf8').trim().split('\n');
  const keys = head.split(',');
  return lines.map(l => Object.fromEntries(l.split(',').map((v, i) => [keys[i], keys[i] === 'drone' ? v : Number(v)])));
}

const close = (a, b) => Math.abs(a - b) <= 1e-12 * Math.max(1, Math.abs(b));

async function checkScatter(page, summary) {
  const csv = readCsv(path.join(runDir, 'scatter_run.csv'));
  const live = await scatterNumbers(page);
  await page.screenshot({ path: path.join(outDir, 'scatter.png'), fullPage: true });
  console.log('page: ' + JSON.stringify(Object.assign({}, live, { rows: live.rows.length })));
  check(live.mission === 'scatter' && !live.areaShown, 'the page shows the scatter panel, not the area map');
  check(summary.drops_recorded > 0 && live.drops === summary.drops_recorded && csv.length === live.drops,
        `drops on the page ${live.drops} = summary ${summary.drops_recorded} = scatter_run.csv ${csv.length}`);
  check(close(live.delta, summary.cumulative_delta), `cumulative delta ${live.delta} = summary ${summary.cumulative_delta}`);
  const same = csv.length === live.rows.length && csv.every((c, i) => {
    const r = live.rows[i];
    return r.sensor === c.sensor && close(r.x, c.landed_x) && close(r.y, c.landed_y) && close(r.delta, c.delta) &&
           close(r.cumulative, c.cumulative_delta);
  });
  check(same, 'every drop on the page (sensor, landing, delta, cumulative delta) equals scatter_run.csv');
  check(live.drones === summary.drones, `map shows ${live.drones} drones, the mission has ${summary.drones}`);
  check(live.landings === csv.length, `map shows ${live.landings} landings`);
  check(live.candidates > 0, `map shows ${live.candidates} candidates`);
  return live;
}

async function checkScatterReplay(page, summary) {
  const end = await scatterNumbers(page);
  check(end.drops === summary.drops_recorded && close(end.delta, summary.cumulative_delta),
        `replay at the end: ${end.drops} drops, cumulative delta ${end.delta}`);
  const half = await slideToHalf(page);
  const mid = await scatterNumbers(page);
  await page.screenshot({ path: path.join(outDir, 'scatter-replay-half.png'), fullPage: true });
  check(mid.drops < end.drops && mid.landings === mid.drops && mid.delta < end.delta,
        `replay at t = ${half.toFixed(1)}: ${mid.drops} < ${end.drops} drops, delta ${mid.delta} < ${end.delta}`);
}

async function ropewayNumbers(page) {
  return page.evaluate(() => {
    const v = id => Number(document.getElementById(id).dataset.value);
    return {
      mission: document.body.dataset.mission,
      h: [1, 2, 3, 4, 5].map(i => v(`ropeway-h${i}`)),
      observations: v('ropeway-observations'), achieved: v('ropeway-achieved'), lostCount: v('ropeway-lost'),
      generated: v('counter-generated'), delivered: v('counter-delivered'),
      retransmissions: v('counter-retransmissions'),
      cameras: document.querySelectorAll('#ropeway-map g.camera[transform]').length,
      dead: [...document.querySelectorAll('#ropeway-map g.camera.dead')].map(g => g.dataset.agent),
      ropes: document.querySelectorAll('#ropeway-map line.rope').length,
      points: [...document.querySelectorAll('#ropeway-map circle.point')].map(c => Number(c.dataset.coverage)),
      areaShown: document.getElementById('map').getClientRects().length > 0,
    };
  });
}

function sumAgents(summary, key) {
  return Object.values(summary.agents).reduce((n, c) => n + (c[key] || 0), 0);
}

async function checkRopeway(page, summary) {
  const cov = JSON.parse(fs.readFileSync(path.join(runDir, 'coverage.json'), 'utf8'));
  const live = await ropewayNumbers(page);
  await page.screenshot({ path: path.join(outDir, 'ropeway.png'), fullPage: true });
  console.log('page: ' + JSON.stringify(Object.assign({}, live, { points: live.points.length })));
  check(live.mission === 'ropeway' && !live.areaShown, 'the page shows the ropeway panel, not the area map');
  const h = ['H1', 'H2', 'H3', 'H4', 'H5'].map(k => cov.scores[k]);
  check(h.every((x, i) => close(live.h[i], x)), `H1..H5 on the page ${live.h} = coverage.json ${h}`);
  check(h.every((x, i) => close(summary.coverage.scores[`H${i + 1}`], x)), 'summary.json carries the same H1..H5');
  check(live.points.length === summary.monitoring_points &&
        live.points.every((c, u) => close(c, cov.points[u].coverage)),
        `C_u of all ${live.points.length} points on the map = coverage.json`);
  const achieved = cov.points.filter(p => p.coverage >= p.quota - 1e-9).length;
  check(live.achieved === achieved, `${live.achieved} points at their quota = coverage.json ${achieved}`);
  check(summary.observations_delivered > 0 && live.observations === summary.observations_delivered,
        `observations ${live.observations} = summary ${summary.observations_delivered}`);
  check(live.generated === sumAgents(summary, 'generated'), `generated ${live.generated} = ${sumAgents(summary, 'generated')}`);
  check(live.delivered === sumAgents(summary, 'delivered'), `delivered ${live.delivered} = ${sumAgents(summary, 'delivered')}`);
  check(live.retransmissions === summary.retransmissions,
        `retransmissions ${live.retransmissions} = ${summary.retransmissions}`);
  check(live.cameras === summary.cameras && live.ropes === summary.cameras,
        `map shows ${live.cameras} cameras on ${live.ropes} ropes, the mission has ${summary.cameras}`);
  const lost = cov.lost.map(l => l.camera);
  check(JSON.stringify(live.dead) === JSON.stringify(lost) && live.lostCount === lost.length,
        `dead cameras marked ${JSON.stringify(live.dead)} = coverage.json ${JSON.stringify(lost)}`);
  return live;
}

async function checkRopewayReplay(page, summary) {
  const end = await ropewayNumbers(page);
  check(close(end.h[0], summary.coverage.scores.H1) && end.observations === summary.observations_delivered,
        `replay at the end: H1 ${end.h[0]}, ${end.observations} observations`);
  const half = await slideToHalf(page);
  const mid = await ropewayNumbers(page);
  await page.screenshot({ path: path.join(outDir, 'ropeway-replay-half.png'), fullPage: true });
  check(mid.observations < end.observations && mid.cameras === end.cameras,
        `replay at t = ${half.toFixed(1)}: ${mid.observations} < ${end.observations} observations, ${mid.cameras} cameras`);
}

// The page redraws in requestAnimationFrame (render after redraw()); a frame
// callback queued after the change runs once that render is done.
function afterRender(page) {
  return page.evaluate(() => new Promise(resolve => requestAnimationFrame(() => resolve())));
}

async function slideToHalf(page) {
  const half = await page.evaluate(() => {
    const s = document.getElementById('slider');
    s.value = String(Number(s.max) / 2);
    s.dispatchEvent(new Event('input'));
    return Number(s.max) / 2;
  });
  await afterRender(page);
  return half;
}

async function pageNumbers(page) {
  return page.evaluate(() => {
    const v = id => Number(document.getElementById(id).dataset.value);
    return {
      mscr: v('mscr-value'), generated: v('counter-generated'), delivered: v('counter-delivered'),
      duplicates: v('counter-duplicates'), retransmissions: v('counter-retransmissions'),
      agents: document.querySelectorAll('#map g.agent[transform]').length,
      blocks: document.querySelectorAll('#map rect.block').length,
    };
  });
}

(async () => {
  fs.mkdirSync(outDir, { recursive: true });
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'covernet-chromium-'));
  // Never a downloaded browser: the system's chromium, isolated, offline.
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: '/usr/bin/chromium',
    headless: true,
    viewport: { width: 1280, height: 860 },
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync'],
  });
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', e => { console.log('page error: ' + e.message); failures++; });
  try {
    // The page must load while the station still serves: it lingers 20 s after the mission.
    const run = spawn(path.join(binDir, 'covernet'),
                      ['run', scenario, '--out', runDir, '--http', '127.0.0.1:8470', '--dashboard-linger', '20', '-q'],
                      { stdio: ['ignore', 'pipe', 'pipe'] });
    let runOut = '', runErr = '';
    run.stdout.on('data', d => runOut += d);
    run.stderr.on('data', d => runErr += d);
    const runExit = exited(run);
    const addressFile = path.join(runDir, 'dashboard', 'address');
    const url = (await waitFor('the dashboard address', () => fs.existsSync(addressFile) &&
                               fs.readFileSync(addressFile, 'utf8').trim())).trim();
    console.log('dashboard at ' + url);
    await page.goto(url);
    await page.waitForSelector('body[data-status="over"]', { timeout: 120000 });
    const code = await runExit;
    check(code === 0, `covernet run exited ${code}`);
    check(/dashboard at http:\/\/127\.0\.0\.1:\d+\//.test(runErr), 'covernet run printed the dashboard address');
    if (code !== 0) console.log(runErr);
    const summary = JSON.parse(fs.readFileSync(path.join(runDir, 'summary.json'), 'utf8'));
    if (scatter) {
      await checkScatter(page, summary);
    } else if (ropeway) {
      await checkRopeway(page, summary);
    } else {
      const live = await pageNumbers(page);
      await page.screenshot({ path: path.join(outDir, 'dashboard.png'), fullPage: true });
      console.log('page: ' + JSON.stringify(live));
      check(Math.abs(live.mscr - summary.final_mscr) < 1e-12, `MSCR ${live.mscr} = summary ${summary.final_mscr}`);
      check(live.generated === summary.generated, `generated ${live.generated} = ${summary.generated}`);
      check(live.delivered === summary.delivered, `delivered ${live.delivered} = ${summary.delivered}`);
      check(live.duplicates === summary.duplicates_dropped, `duplicates ${live.duplicates} = ${summary.duplicates_dropped}`);
      check(live.retransmissions === summary.retransmissions,
            `retransmissions ${live.retransmissions} = ${summary.retransmissions}`);
      const agents = Object.keys(summary.agents).length;
      check(agents > 0 && live.agents === agents, `map shows ${live.agents} agents, the mission has ${agents}`);
      check(live.blocks > 0, `map shades ${live.blocks} sensed blocks`);
    }

    // Replay the recorded run: same final numbers; the slider goes back in time.
    const replay = spawn(path.join(binDir, 'covernet'), ['replay', runDir, '--http', '127.0.0.1:0', '--for', '120'],
                         { stdio: ['ignore', 'pipe', 'inherit'] });
    const replayExit = exited(replay);
    let replayOut = '';
    replay.stdout.on('data', d => replayOut += d);
    const replayUrl = await waitFor('the replay address', () => (replayOut.match(/dashboard at (\S+)/) || [])[1]);
    await page.goto(replayUrl);
    await page.waitForSelector('body[data-status="replay"]');
    await afterRender(page);
    if (scatter) {
      await checkScatterReplay(page, summary);
    } else if (ropeway) {
      await checkRopewayReplay(page, summary);
    } else {
      const end = await pageNumbers(page);
      check(Math.abs(end.mscr - summary.final_mscr) < 1e-12 && end.delivered === summary.delivered,
            `replay at the end: MSCR ${end.mscr}, delivered ${end.delivered}`);
      const half = await slideToHalf(page);
      const mid = await pageNumbers(page);
      await page.screenshot({ path: path.join(outDir, 'replay-half.png'), fullPage: true });
      check(mid.mscr < end.mscr && mid.blocks < end.blocks,
            `replay at t = ${half.toFixed(1)}: MSCR ${mid.mscr} < ${end.mscr}, ${mid.blocks} < ${end.blocks} blocks`);
    }
    replay.kill('SIGTERM');
    check((await replayExit) === 0, 'covernet replay stops cleanly on SIGTERM');
  } catch (e) {
    console.log('FAIL ' + e.stack);
    failures++;
    await page.screenshot({ path: path.join(outDir, 'failure.png'), fullPage: true }).catch(() => {});
  } finally {
    await context.close();
    fs.rmSync(profile, { recursive: true, force: true });
  }
  console.log(failures === 0 ? 'e2e: all checks passed' : `e2e: ${failures} check(s) failed`);
  process.exit(failures === 0 ? 0 : 1);
})();
