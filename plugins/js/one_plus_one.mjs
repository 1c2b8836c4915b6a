// js-one-plus-one: a (1+λ) evolution strategy with the 1/5th success rule, as an optbench
// optimiser plugin (docs/protocol.md, version 1). Plain Node.js, no npm packages.
//
// Channel (protocol §1): requests are read line by line from the descriptor in
// OPTBENCH_PROTOCOL_IN (default 3), replies written to OPTBENCH_PROTOCOL_OUT (default 4).
// stdout and stderr are only a log; nothing of the protocol is ever written there.
import fs from "node:fs";
import readline from "node:readline";

const NAME = "js-one-plus-one";
const VERSION = "0.1.0";
const PROTOCOL = 1;
const DEFAULTS = { sigma0: 0.2, batch: 1 };
const UP = Math.exp(1 / 3);      // step factor after a success
const DOWN = Math.exp(-1 / 12);  // after a failure: UP^(-1/4), so the step is stationary at a 1/5 success rate
const S_MAX = 1e3;               // cap on the relative step (in box widths): past 2 widths reflection wraps anyway; avoids overflow to Infinity

const IN = Number(process.env.OPTBENCH_PROTOCOL_IN ?? 3);
const OUT = Number(process.env.OPTBENCH_PROTOCOL_OUT ?? 4);

// ---- the generator: xoshiro128** (Blackman & Vigna), its state filled by splitmix32(seed32) ----
// splitmix32 is the 32-bit splitmix with the hash-prospector constants (0x21f0aaad, 0x735a2d97):
//   a += 0x9e3779b9; t = a ^ a>>>16; t *= 0x21f0aaad; t ^= t>>>15; t *= 0x735a2d97; t ^= t>>>15.
function splitmix32(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x9e3779b9) >>> 0;
    let t = a ^ (a >>> 16);
    t = Math.imul(t, 0x21f0aaad);
    t ^= t >>> 15;
    t = Math.imul(t, 0x735a2d97);
    return (t ^ (t >>> 15)) >>> 0;
  };
}
const rotl = (x, k) => (x << k) | (x >>> (32 - k));
function xoshiro128ss(seed32) {
  const sm = splitmix32(seed32);
  const s = Uint32Array.of(sm(), sm(), sm(), sm()); // never all zero: splitmix32 is a bijection of a counter
  return () => {
    const r = Math.imul(rotl(Math.imul(s[1], 5), 7), 9) >>> 0;
    const t = s[1] << 9;
    s[2] ^= s[0]; s[3] ^= s[1]; s[1] ^= s[2]; s[0] ^= s[3];
    s[2] ^= t; s[3] = rotl(s[3], 11);
    return r;
  };
}
// uniform double in [0, 1) with 53 random bits (two draws: 27 high + 26 low bits)
const uniform = (next) => ((next() >>> 5) * 67108864 + (next() >>> 6)) / 9007199254740992;
// standard normal by Box-Muller, cosine branch only (the sine branch is discarded: no hidden cache to reset).
// 1 - u is in (0, 1], so log never sees 0.
const normal = (next) => {
  const u1 = 1 - uniform(next), u2 = uniform(next);
  return Math.sqrt(-2 * Math.log(u1)) * Math.cos(2 * Math.PI * u2);
};

// Bounds: a coordinate outside [l, u] is reflected (mirrored at the bounds, repeatedly, i.e.
// folded with period 2(u - l)), then clamped to [l, u] to absorb rounding.
function reflect(x, l, u) {
  const w = u - l;
  if (!(w > 0)) return l;
  if (x < l || x > u) {
    let y = (x - l) % (2 * w);
    if (y < 0) y += 2 * w;
    x = l + (y > w ? 2 * w - y : y);
  }
  return Math.min(u, Math.max(l, x));
}

// ---- protocol state ----
class Fault extends Error {
  constructor(kind, message) { super(message); this.kind = kind; }
}
let greeted = false;
let run = null; // per-run state; replaced at every start (nothing survives from one run to the next)

function send(obj) {
  // synchronous, whole line; JSON.stringify writes doubles in shortest round-trip form
  const buf = Buffer.from(JSON.stringify(obj) + "\n", "utf8");
  let off = 0;
  while (off < buf.length) {
    try {
      off += fs.writeSync(OUT, buf, off, buf.length - off);
    } catch (e) {
      if (e.code !== "EAGAIN") throw e; // a non-blocking descriptor that is full: try again
    }
  }
}

const isNum = (v) => typeof v === "number" && Number.isFinite(v);
const isVec = (v, n) => Array.isArray(v) && v.length === n && v.every(isNum);

function hello(msg) {
  const p = msg.protocol;
  if (!Array.isArray(p) || p.length !== 2 || !p.every(Number.isInteger))
    throw new Fault("internal", `hello.protocol must be [min, max], got ${JSON.stringify(p)}`);
  if (!(p[0] <= PROTOCOL && PROTOCOL <= p[1]))
    throw new Fault("unsupported", `plugin speaks ${PROTOCOL}, optbench supports ${p[0]}..${p[1]}`);
  if (msg.role !== "optimizer")
    throw new Fault("role", `${NAME} is an optimizer, asked for role ${JSON.stringify(msg.role)}`);
  greeted = true;
  return {
    type: "hello", protocol: PROTOCOL, name: NAME, version: VERSION,
    libraries: { node: process.versions.node },
    params: { ...DEFAULTS },
    capabilities: { reusable: true },
  };
}

function start(msg) {
  run = null; // a failed start leaves no run behind
  if (!greeted) throw new Fault("internal", "start before hello");
  const { dim, lower, upper, x0, seed32 } = msg;
  if (!Number.isInteger(dim) || dim < 1) throw new Fault("internal", `start.dim must be an integer >= 1, got ${JSON.stringify(dim)}`);
  if (!isVec(lower, dim) || !isVec(upper, dim) || !isVec(x0, dim))
    throw new Fault("internal", `start: lower, upper and x0 must each have ${dim} finite numbers`);
  for (let i = 0; i < dim; i++)
    if (!(lower[i] <= upper[i])) throw new Fault("unsupported", `start: lower[${i}] > upper[${i}]`);
  // seed32 only: JSON.parse turns the u64 `seed` into an inexact double (protocol §1)
  if (!Number.isInteger(seed32) || seed32 < 1 || seed32 > 0xffffffff)
    throw new Fault("internal", `start.seed32 must be an integer in 1..2^32-1, got ${JSON.stringify(seed32)}`);
  const given = msg.params ?? {};
  for (const k of Object.keys(given))
    if (!(k in DEFAULTS)) throw new Fault("invalid_params", `unknown parameter '${k}' (allowed: ${Object.keys(DEFAULTS).join(", ")})`);
  const opt = { ...DEFAULTS };
  for (const [k, v] of Object.entries(given)) if (v !== null) opt[k] = v; // null: the default
  if (!isNum(opt.sigma0) || !(opt.sigma0 > 0)) throw new Fault("invalid_params", `sigma0 must be a number > 0, got ${JSON.stringify(opt.sigma0)}`);
  if (!Number.isInteger(opt.batch) || opt.batch < 1) throw new Fault("invalid_params", `batch must be an integer >= 1, got ${JSON.stringify(opt.batch)}`);

  run = {
    ...opt, dim, lower, upper,
    next: xoshiro128ss(seed32),
    width: lower.map((l, i) => upper[i] - l),
    parent: x0.map((x, i) => reflect(x, lower[i], upper[i])), // x0 is in the box; the reflection is only a guard
    fparent: null,   // null until x0 is told
    s: opt.sigma0,   // relative step: coordinate i moves by s * (upper[i] - lower[i]) * N(0,1)
    nextId: 0,
    pending: null,   // { ids, points } of the last generation, until told
  };
  return {
    type: "started",
    config: {
      sigma0: opt.sigma0, batch: opt.batch,
      rule: "1/5 success",
      success: "best child <= parent",
      factors: { success: UP, failure: DOWN, max_step: S_MAX },
      step: "sigma * (upper - lower) per coordinate",
      bounds: "reflect, then clamp",
      prng: "xoshiro128** seeded by splitmix32(seed32)",
      normal: "Box-Muller, cosine branch, 53-bit uniforms",
      first: "x0",
      seed: seed32,
    },
    library_seed: seed32,
  };
}

function ask() {
  if (!run) throw new Fault("internal", "ask before start");
  let points;
  if (run.fparent === null) {
    points = [run.parent.slice()]; // first generation: evaluate the parent, x0
  } else {
    points = [];
    for (let k = 0; k < run.batch; k++)
      points.push(run.parent.map((x, i) =>
        reflect(x + run.s * run.width[i] * normal(run.next), run.lower[i], run.upper[i])));
  }
  const ids = points.map(() => run.nextId++);
  run.pending = { ids, points };
  return { type: "points", ids, points };
}

function tell(msg) {
  if (!run || !run.pending) throw new Fault("internal", "tell without a preceding ask");
  const { ids, points } = run.pending;
  if (!Array.isArray(msg.ids) || msg.ids.length !== ids.length || msg.ids.some((id, k) => id !== ids[k]))
    throw new Fault("internal", `tell.ids ${JSON.stringify(msg.ids)} are not the ids asked, ${JSON.stringify(ids)}`);
  if (!Array.isArray(msg.values) || msg.values.length !== ids.length)
    throw new Fault("internal", `tell.values must have ${ids.length} entries`);
  // null (no finite value, or a failed evaluation: `failed` needs no other handling) ranks as +inf
  const f = msg.values.map((v) => (v === null ? Infinity : isNum(v) ? v : NaN));
  if (f.some(Number.isNaN)) throw new Fault("internal", "tell.values must be numbers or null");
  run.pending = null;
  if (run.fparent === null) { // the parent's own value
    run.fparent = f[0];
    return { type: "ok" };
  }
  let best = 0;
  for (let k = 1; k < f.length; k++) if (f[k] < f[best]) best = k; // first of the ties
  if (f[best] <= run.fparent) { // success (ties count: lets the search move on plateaus)
    run.parent = points[best];
    run.fparent = f[best];
    run.s = Math.min(run.s * UP, S_MAX);
  } else {
    run.s *= DOWN;
  }
  return { type: "ok" };
}

function handle(msg) {
  if (msg === null || typeof msg !== "object" || Array.isArray(msg))
    throw new Fault("internal", "a message must be a JSON object");
  switch (msg.type) {
    case "hello": return hello(msg);
    case "start": return start(msg);
    case "ask": return ask(msg);
    case "tell": return tell(msg);
    case "stop": run = null; return { type: "stopped" };
    case "define": case "evaluate":
      throw new Fault("role", `${NAME} is an optimizer, got a problem's '${msg.type}'`);
    default:
      throw new Fault("internal", `unknown message type ${JSON.stringify(msg.type)}`);
  }
}

// One request, one reply, strictly in order: `for await` takes the next line only after
// the previous one was answered (handle and send are synchronous).
const rl = readline.createInterface({ input: fs.createReadStream(null, { fd: IN }), crlfDelay: Infinity });
for await (const line of rl) {
  if (line.trim() === "") continue; // a blank line is not a request: nothing to answer
  let reply;
  try {
    reply = handle(JSON.parse(line));
  } catch (e) {
    const kind = e instanceof Fault ? e.kind : "internal";
    const message = String(e && e.message ? e.message : e).split(/\r?\n/)[0]; // one line on the channel
    console.error(e instanceof Fault ? `${NAME}: error(${kind}): ${message}` : e && e.stack ? e.stack : String(e)); // the stack goes to the log only
    reply = { type: "error", kind, message };
  }
  send(reply);
}
// end of input: optbench closed descriptor 3
process.exit(0);
