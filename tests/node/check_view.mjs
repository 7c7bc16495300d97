// helix-view in a real browser: starts helix-view, opens its page in Debian's chromium (headless,
// driven by playwright-core), replays a recording onto the view's domain (helix-replay), then
// checks what the page drew against the recording, read here with the reference readers
// (@mcap/core, Foxglove's OMG IDL decoder): the plan line has one vertex per goal sample, the
// flown path and the plotted series one point per 0.1 s of the vehicle's stamps (the view's
// thinning rule, recomputed here), the 3-D canvas shows the plan's and the flown path's colours,
// every service of the recording is in the health table; saves a screenshot.
//
//   node check_view.mjs --view HELIX_VIEW --replay HELIX_REPLAY --recording RUN.mcap
//                       --domain D --screenshot OUT.png [--chromium PATH] [--rate-factor R]
// PATH: Debian's chromium-headless-shell by default (the chromium package's own binary works too).
// Exit 0 when every check holds; the figures on stdout as JSON, the failures on stderr.
import { spawn } from "node:child_process";
import { readFileSync } from "node:fs";
import { McapIndexedReader } from "@mcap/core";
import { parseIDL } from "@foxglove/omgidl-parser";
import { MessageReader } from "@foxglove/omgidl-serialization";
import { chromium } from "playwright-core";

const arg = (name, fallback) => {
  const at = process.argv.indexOf(name);
  return at >= 0 ? process.argv[at + 1] : fallback;
};
const view = arg("--view"), replay = arg("--replay"), recording = arg("--recording");
const domain = arg("--domain"), screenshot = arg("--screenshot");
const browserPath = arg("--chromium", "/usr/bin/chromium-headless-shell");
const errors = [];
const fail = (what) => errors.push(what);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// ---- what the recording holds, by the reference readers ----------------------------------------
const bytes = new Uint8Array(readFileSync(recording));
const indexed = await McapIndexedReader.Initialize({
  readable: {
    size: async () => BigInt(bytes.length),
    read: async (offset, size) => bytes.subarray(Number(offset), Number(offset + size)),
  },
});
const wanted = ["helix/planned_trajectory", "helix/vehicle_state", "helix/tracking_status", "helix/health"];
const readers = new Map();
for (const [id, ch] of indexed.channelsById) {
  if (!wanted.includes(ch.topic)) continue;
  const schema = indexed.schemasById.get(ch.schemaId);
  const text = new TextDecoder().decode(schema.data);
  readers.set(id, { topic: ch.topic, reader: new MessageReader(schema.name, parseIDL(text)) });
}
const seconds = (t) => t.sec + t.nanosec * 1e-9;
const recorded = { plans: [], states: [], statuses: [], services: new Set() };
for await (const m of indexed.readMessages({ topics: wanted })) {
  const r = readers.get(m.channelId);
  const msg = r.reader.readMessage(m.data);
  if (r.topic === "helix/planned_trajectory") recorded.plans.push(msg);
  else if (r.topic === "helix/vehicle_state") recorded.states.push(seconds(msg.stamp));
  else if (r.topic === "helix/tracking_status") recorded.statuses.push(seconds(msg.stamp));
  else recorded.services.add(msg.service);
}
// The view's rule: a point when the stamp is 0.1 s (less 1 us) past the last point's.
const thinned = (stamps) => {
  let n = 0, last = -Infinity;
  for (const t of stamps) if (t >= last + 0.1 - 1e-6) { ++n; last = t; }
  return n;
};
const expected = {
  planSamples: recorded.plans.at(-1)?.samples.length ?? 0,
  flownPoints: thinned(recorded.states),
  seriesPoints: thinned(recorded.statuses),
  services: [...recorded.services].filter((s) => !s.startsWith("helix-record")).sort(),
};
if (expected.planSamples === 0) fail("the recording holds no plan");

// ---- helix-view, the browser, the replay --------------------------------------------------------
const children = [];
const start = (exe, args) => {
  const p = spawn(exe, args, { stdio: ["ignore", "pipe", "pipe"] });
  p.output = "";
  p.stdout.on("data", (d) => (p.output += d));
  p.stderr.on("data", (d) => (p.output += d));
  p.exited = new Promise((resolve) => p.on("exit", (code, signal) => resolve(code ?? signal)));
  children.push(p);
  return p;
};
const until = async (what, ok, ms) => {
  const end = Date.now() + ms;
  while (Date.now() < end) {
    if (await ok()) return true;
    await sleep(100);
  }
  fail(`timed out waiting for ${what}`);
  return false;
};

const helixView = start(view, ["--domain", domain, "--port", "0"]);
let url;
await until("helix-view's address", () => (url = helixView.output.match(/http:\/\/[0-9.]+:\d+\//)?.[0]), 20000);
let browser, page, shown = {};
try {
  if (!url) throw new Error(`helix-view did not start: ${helixView.output}`);
  browser = await chromium.launch({
    executablePath: browserPath,
    args: ["--no-sandbox", "--no-proxy-server", "--use-angle=swiftshader", "--enable-unsafe-swiftshader"],
  });
  page = await browser.newPage({ viewport: { width: 1600, height: 900 } });
  page.on("pageerror", (e) => fail(`page error: ${e.message}`));
  page.on("console", (m) => m.type() === "error" && fail(`page console: ${m.text()}`));
  await page.goto(url);
  await until("the page's live connection", () =>
    page.evaluate(() => document.getElementById("connection").textContent === "live"), 20000);
  const replayer = start(replay, ["--recording", recording, "--domain", domain, "--rate-factor", arg("--rate-factor", "1"),
    "--topics", ...wanted, "--wait-for-reader", "20"]);
  const replayed = await replayer.exited;
  if (replayed !== 0) fail(`helix-replay exited with ${replayed}: ${replayer.output}`);
  const figures = () => page.evaluate(() => ({ ...window.helixView }));
  await until("the page to draw the whole flight", async () => {
    shown = await figures();
    return shown.planSamples === expected.planSamples && shown.flownPoints >= expected.flownPoints * 0.98 &&
      shown.seriesPoints >= expected.seriesPoints * 0.98;
  }, 20000);
  await sleep(500);  // the last updates, the next frame
  shown = await figures();
  // The colours of the plan and of the flown path on the 3-D canvas (read back: preserveDrawingBuffer).
  shown.pixels = await page.evaluate(() => {
    const gl = document.querySelector("#scene canvas");
    const c = document.createElement("canvas");
    c.width = gl.width; c.height = gl.height;
    const g = c.getContext("2d");
    g.drawImage(gl, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const near = (i, rgb) => Math.abs(d[i] - rgb[0]) + Math.abs(d[i + 1] - rgb[1]) + Math.abs(d[i + 2] - rgb[2]) < 40;
    let plan = 0, flown = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (near(i, [0x5e, 0x81, 0xac])) ++plan;
      if (near(i, [0xd0, 0x87, 0x70])) ++flown;
    }
    return { plan, flown };
  });
  shown.healthRows = await page.evaluate(() =>
    [...document.querySelectorAll("#health tbody tr td:first-child")].map((td) => td.textContent).sort());
  await page.screenshot({ path: screenshot });
} catch (e) {
  fail(String(e.stack ?? e));
} finally {
  if (browser) await browser.close();
  helixView.kill("SIGTERM");
  const code = await helixView.exited;
  if (code !== 0) fail(`helix-view exited with ${code} on SIGTERM: ${helixView.output}`);
  for (const c of children) if (c.exitCode === null) c.kill("SIGKILL");
}

// ---- the checks -----------------------------------------------------------------------------------
if (!shown.webgl || !(shown.frames > 0)) fail(`no 3-D frame drawn (webgl ${shown.webgl}, frames ${shown.frames})`);
if (shown.planSamples !== expected.planSamples || shown.drawnPlanSamples !== expected.planSamples) {
  fail(`plan: ${shown.planSamples} samples received, ${shown.drawnPlanSamples} drawn; the recording's plan has ${expected.planSamples}`);
}
const within = (got, want, what) => {
  if (!(Math.abs(got - want) <= 0.02 * want)) fail(`${what}: ${got}, the recording gives ${want} (2 % allowed: DDS may drop a state)`);
};
within(shown.flownPoints, expected.flownPoints, "flown path points");
within(shown.seriesPoints, expected.seriesPoints, "plotted tracking points");
if (!(shown.plottedLoadFactor >= 2 * shown.seriesPoints)) fail(`load-factor plot: ${shown.plottedLoadFactor} points drawn for ${shown.seriesPoints} × 2 lines`);
if (!(shown.pixels?.plan > 50) || !(shown.pixels?.flown > 50)) fail(`3-D canvas: ${JSON.stringify(shown.pixels)} pixels of the plan's and the flown path's colours`);
for (const s of expected.services) {
  if (!shown.healthRows?.includes(s)) fail(`health table: no row for ${s} (rows: ${shown.healthRows})`);
}
if (!shown.primitive || !shown.modesSeen?.includes("TRACKING")) {
  fail(`status: modes ${shown.modesSeen}, primitive '${shown.primitive}': never TRACKING`);
}
console.log(JSON.stringify({ expected, shown }, null, 1));
for (const e of errors) console.error(`check_view: ${e}`);
process.exit(errors.length > 0 ? 1 : 0);
