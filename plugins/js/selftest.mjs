// Standalone test of one_plus_one.mjs over the real channel (docs/protocol.md): spawns the
// plugin with requests on its fd 3 and replies on its fd 4, as optbench does, and checks
// identity, determinism (same seed: bit-identical points, reused or fresh process; other
// seed: other points), bounds, ids, progress on a 5-D sphere, errors, and a clean exit.
//   node plugins/js/selftest.mjs [--transcript FILE]   (FILE: every message, one a line)
// Exits 0 with "selftest: PASS", or 1 with "selftest: FAIL" and the failed checks.
import { spawn } from "node:child_process";
import fs from "node:fs";
import readline from "node:readline";
import { fileURLToPath } from "node:url";

const PLUGIN = fileURLToPath(new URL("./one_plus_one.mjs", import.meta.url));
const DIM = 5, LOWER = Array(DIM).fill(-5), UPPER = Array(DIM).fill(5), X0 = Array(DIM).fill(3);
const EVALS = 200;
// Progress: best/first after 200 evaluations from x0 = [3,3,3,3,3] (first value 45), measured
// over seed32 = 1..1000 (README.md). Batch 1: the 1/5 rule's worst is 1.21e-3, while a fixed
// step (no adaptation) never gets below 2.20e-3 and an inverted rule below 3.31e-3: 2e-3
// separates them. Batch 4 (only 50 generations; best-of-4 succeeds more often than 1/5, so the
// rule adapts poorly): worst 0.17, fixed step median 3.9e-2: 0.25 is only a "makes progress" check.
const PROGRESS = { 1: 2e-3, 4: 0.25 };
const SEED_A = 11400714819323198485n, SEED_B = 6364136223846793005n;
const sphere = (x) => x.reduce((s, v) => s + v * v, 0);
const fold32 = (seed) => Number((seed ^ (seed >> 32n)) & 0xffffffffn) || 1; // protocol §3, start.seed32

const transcriptPath = process.argv[2] === "--transcript" ? process.argv[3] : null;
const transcript = [];
const failures = [];
let checks = 0;
function check(ok, what) {
  checks++;
  if (!ok) { failures.push(what); console.log(`  FAIL ${what}`); }
  return ok;
}

const withTimeout = (p, ms, what) =>
  Promise.race([p, new Promise((_, rej) => setTimeout(() => rej(new Error(`timeout: ${what}`)), ms).unref())]);

class Plugin {
  constructor() {
    this.child = spawn(process.execPath, [PLUGIN], {
      stdio: ["ignore", "inherit", "inherit", "pipe", "pipe"],
      env: { ...process.env, OPTBENCH_PROTOCOL_IN: "3", OPTBENCH_PROTOCOL_OUT: "4" },
    });
    this.exited = new Promise((res) => this.child.on("exit", (code, signal) => res({ code, signal })));
    this.replies = readline.createInterface({ input: this.child.stdio[4], crlfDelay: Infinity })[Symbol.asyncIterator]();
  }
  // one request, exactly one reply (protocol §1); returns [parsed reply, raw line]
  async request(line) {
    transcript.push(line);
    this.child.stdio[3].write(line + "\n");
    const { value, done } = await withTimeout(this.replies.next(), 10000, line.slice(0, 40));
    if (done) throw new Error(`no reply to ${line.slice(0, 60)}`);
    transcript.push(value);
    return [JSON.parse(value), value];
  }
  async call(obj) { return (await this.request(JSON.stringify(obj)))[0]; }
  async hello() {
    return this.call({ type: "hello", protocol: [1, 1], framework: "selftest", role: "optimizer" });
  }
  async close() { // "close is not a message": the end of descriptor 3
    this.child.stdio[3].end();
    return withTimeout(this.exited, 5000, "exit after close");
  }
}

// the start message, written by hand: the u64 seed must appear as an exact JSON integer
function startLine(seed, params = {}) {
  const msg = {
    type: "start", run: `sphere?dim=${DIM}/js-one-plus-one/${seed}`, dim: DIM,
    lower: LOWER, upper: UPPER, x0: X0, seed: "@SEED@", seed32: fold32(seed),
    budget: { evaluations: EVALS, iterations: null }, params: { sigma0: 0.2, batch: 1, ...params },
  };
  return JSON.stringify(msg).replace('"@SEED@"', seed.toString());
}

// one run of EVALS evaluations; returns the raw points lines and the values
async function runOnce(p, seed, params = {}, label = "") {
  const [started] = await p.request(startLine(seed, params));
  check(started.type === "started" && started.library_seed === fold32(seed), `${label} started, library_seed = seed32`);
  const lines = [], values = [];
  let used = 0, nextId = 0, inBounds = true, idsOk = true;
  while (used < EVALS) {
    const [reply, raw] = await p.request(JSON.stringify({ type: "ask", remaining: EVALS - used }));
    if (!check(reply.type === "points" && reply.points.length >= 1 && reply.ids.length === reply.points.length,
      `${label} ask -> points with one id per point (got ${raw.slice(0, 80)})`)) break;
    lines.push(raw);
    for (const [k, x] of reply.points.entries()) {
      idsOk &&= reply.ids[k] === nextId++;
      inBounds &&= x.length === DIM && x.every((v, i) => Number.isFinite(v) && LOWER[i] <= v && v <= UPPER[i]);
    }
    const n = Math.min(reply.points.length, EVALS - used); // a generation past the budget is never told
    const f = reply.points.slice(0, n).map(sphere);
    values.push(...f);
    used += n;
    if (n < reply.points.length) break;
    const ok = await p.call({ type: "tell", ids: reply.ids, values: f });
    if (!check(ok.type === "ok", `${label} tell -> ok`)) break;
  }
  check(idsOk, `${label} ids count 0, 1, 2, ... within the run`);
  check(inBounds, `${label} every point has ${DIM} finite coordinates within [lower, upper]`);
  const stopped = await p.call({ type: "stop", reason: "budget" });
  check(stopped.type === "stopped", `${label} stop -> stopped`);
  return { lines, values, first: values[0], best: Math.min(...values) };
}

// bit for bit: every coordinate's f64 bits (JSON.stringify is shortest round-trip, so the text agrees too)
function sameBits(a, b) {
  if (a.lines.length !== b.lines.length) return false;
  for (let k = 0; k < a.lines.length; k++) {
    const x = JSON.parse(a.lines[k]).points.flat(), y = JSON.parse(b.lines[k]).points.flat();
    if (x.length !== y.length) return false;
    const bx = new BigUint64Array(Float64Array.from(x).buffer), by = new BigUint64Array(Float64Array.from(y).buffer);
    if (bx.some((v, i) => v !== by[i])) return false;
  }
  return true;
}

function progress(r, label, batch = 1) {
  const ratio = r.best / r.first;
  console.log(`  ${label}: ${r.values.length} evaluations, first ${r.first}, best ${r.best.toExponential(3)}, best/first ${ratio.toExponential(3)}`);
  check(ratio < PROGRESS[batch], `${label} best/first ${ratio.toExponential(3)} < ${PROGRESS[batch]}`);
}

async function main() {
  console.log(`selftest: ${PLUGIN} (node ${process.versions.node})`);
  // process 1: hello, then three runs in the same (reused) process
  const p1 = new Plugin();
  const h = await p1.hello();
  check(h.type === "hello" && h.protocol === 1 && h.name === "js-one-plus-one" && h.version === "0.1.0",
    "hello -> protocol 1, js-one-plus-one 0.1.0");
  check(h.libraries?.node === process.versions.node, "hello.libraries.node");
  check(JSON.stringify(h.params) === '{"sigma0":0.2,"batch":1}', "hello.params = {sigma0: 0.2, batch: 1}");
  check(h.capabilities?.reusable === true, "hello.capabilities.reusable");
  const a1 = await runOnce(p1, SEED_A, {}, "p1 seed A");
  const a2 = await runOnce(p1, SEED_A, {}, "p1 seed A again");
  const b = await runOnce(p1, SEED_B, {}, "p1 seed B");
  check(a1.values.length === EVALS && a1.first === sphere(X0), `run A has ${EVALS} evaluations, the first at x0`);
  check(sameBits(a1, a2), "same seed, reused process: bit-identical points");
  check(!sameBits(a1, b), "other seed: other points");
  progress(a1, "seed A");
  progress(b, "seed B");
  const e1 = await p1.close();
  check(e1.code === 0 && e1.signal === null, `p1 exits 0 after close (got ${JSON.stringify(e1)})`);

  // process 2: fresh; the same seed gives the same points; then batch 4, then seed A again
  const p2 = new Plugin();
  await p2.hello();
  const a3 = await runOnce(p2, SEED_A, {}, "p2 seed A");
  check(sameBits(a1, a3), "same seed, fresh process: bit-identical points");
  const c = await runOnce(p2, SEED_A, { batch: 4 }, "p2 batch 4");
  check(JSON.parse(c.lines[1]).points.length === 4, "batch 4: four children per ask");
  progress(c, "batch 4", 4);
  const a4 = await runOnce(p2, SEED_A, {}, "p2 seed A after batch 4");
  check(sameBits(a1, a4), "same seed after a run with other params: bit-identical points (state reset)");

  // errors: one line, the right kind, and the process goes on answering
  const err = async (obj, kind, what) => {
    const r = await p2.call(obj);
    check(r.type === "error" && r.kind === kind && typeof r.message === "string" && !/[\r\n]/.test(r.message),
      `${what} -> error(${kind}) (got ${JSON.stringify(r)})`);
  };
  await err({ type: "hello", protocol: [2, 3], framework: "selftest", role: "optimizer" }, "unsupported", "hello protocol [2,3]");
  await err({ type: "hello", protocol: [1, 1], framework: "selftest", role: "problem" }, "role", "hello role problem");
  await err({ type: "frobnicate" }, "internal", "unknown type");
  const [bad] = await p2.request(startLine(SEED_A, { popsize: 3 }));
  check(bad.type === "error" && bad.kind === "invalid_params", `start with an unknown parameter -> error(invalid_params) (got ${JSON.stringify(bad)})`);
  await err({ type: "ask", remaining: 1 }, "internal", "ask after a failed start");
  const [bare] = await p2.request("not json");
  check(bare.type === "error" && bare.kind === "internal", "a line that is not JSON -> error(internal)");
  const h2 = await p2.hello();
  check(h2.type === "hello" && h2.protocol === 1, "the process still answers after errors");
  const e2 = await p2.close();
  check(e2.code === 0 && e2.signal === null, `p2 exits 0 after close (got ${JSON.stringify(e2)})`);
}

try {
  await main();
} catch (e) {
  check(false, `exception: ${e && e.stack ? e.stack : e}`);
}
if (transcriptPath) fs.writeFileSync(transcriptPath, transcript.join("\n") + "\n");
console.log(failures.length === 0
  ? `selftest: PASS (${checks} checks)`
  : `selftest: FAIL (${failures.length} of ${checks} checks failed)`);
process.exit(failures.length === 0 ? 0 : 1);
