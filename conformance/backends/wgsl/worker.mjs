// brdfgen's WGSL worker: one long-lived Node process per brdfgen run (conformance/backends/wgsl/
// node_worker.cpp starts it), so that Dawn's 0.2 s start and naga's WebAssembly load are paid
// once. It reads one JSON request per line on stdin and writes one JSON reply per line on
// stdout; bulk floats travel through files the C++ side names (inputs it wrote, outputs this
// process writes), never through the pipe. Requests:
//   {op: "hello"}                                  -> {ok, naga, dawn: {adapter...} | dawnError}
//   {op: "naga", code}                             -> {ok, words: [u32...]} | {ok: false, error}
//   {op: "dawnLoad", code, label}                  -> {ok, program} | {ok: false, error, messages}
//   {op: "dawnRun", program, count, seed, inFile, inFloats, outFile, outFloats, recordFloats}
//                                                  -> {ok, wallNs}
//   {op: "gc"}                                     -> {ok} after a full garbage collection (node runs
//                                                     with --expose-gc; the tests use it between programs)
// Every reply carries the request's id. Errors are replies, not crashes: the C++ side words
// them for the user.
import fs from 'node:fs';
import readline from 'node:readline';

process.on('uncaughtException', (e) => { process.stderr.write(`worker: uncaught: ${e && e.stack || e}\n`); process.exit(70); });
process.on('unhandledRejection', (e) => { process.stderr.write(`worker: unhandled: ${e && e.stack || e}\n`); process.exit(70); });
const reply = (id, body) => process.stdout.write(JSON.stringify({id, ...body}) + '\n');

let naga = null, nagaError = null;
try {
  naga = await import('naga-wasm');
} catch (e) {
  nagaError = String(e && e.message || e);
}

let dawn = null, dawnError = null;
async function openDawn() {
  if (dawn || dawnError) return;
  try {
    const webgpu = await import('webgpu');
    Object.assign(globalThis, webgpu.globals);
    // Dawn's GL ES backend over Mesa's EGL: the only Dawn backend this machine class runs
    // (Dawn's Vulkan backend refuses Mesa 22's lavapipe). BRDFGEN_DAWN_BACKEND overrides it.
    const backend = process.env.BRDFGEN_DAWN_BACKEND || 'opengles';
    const gpu = webgpu.create([`backend=${backend}`]);
    const adapter = await gpu.requestAdapter({featureLevel: 'compatibility'});
    if (!adapter) throw new Error(`Dawn found no adapter on its ${backend} backend`);
    const features = [...adapter.features];
    const device = await adapter.requestDevice({
      requiredFeatures: features.includes('shader-f16') ? ['shader-f16'] : [],
      requiredLimits: {maxStorageBufferBindingSize: adapter.limits.maxStorageBufferBindingSize},
    });
    device.addEventListener('uncapturederror', (e) => { lastDeviceError = String(e.error.message); });
    // Every Dawn object stays referenced while the device lives: node-webgpu crashes when the
    // garbage collector takes the GPU instance (or a module) that a live device still uses.
    dawn = {gpu, adapter, device, features, backend, programs: []};
  } catch (e) {
    dawnError = String(e && e.message || e);
  }
}
let lastDeviceError = null;

function adapterInfo() {
  const i = dawn.adapter.info;
  return {
    backend: dawn.backend, vendor: i.vendor, architecture: i.architecture, device: i.device,
    description: i.description, shaderF16: dawn.features.includes('shader-f16'),
    timestampQuery: dawn.features.includes('timestamp-query'),
    maxStorageBufferBindingSize: dawn.device.limits.maxStorageBufferBindingSize,
    maxComputeWorkgroupsPerDimension: dawn.device.limits.maxComputeWorkgroupsPerDimension,
  };
}

async function dawnLoad(req) {
  await openDawn();
  if (!dawn) return {ok: false, error: dawnError};
  const {device} = dawn;
  device.pushErrorScope('validation');
  const module = device.createShaderModule({code: req.code, label: req.label});
  const info = await module.getCompilationInfo();
  const messages = info.messages.map((m) => ({type: m.type, line: m.lineNum, column: m.linePos, message: m.message}));
  const errors = messages.filter((m) => m.type === 'error');
  let pipeline = null, pipelineError = null;
  if (errors.length === 0) {
    try {
      pipeline = await device.createComputePipelineAsync({layout: 'auto', compute: {module, entryPoint: 'main'}});
    } catch (e) {
      pipelineError = String(e && e.message || e);
    }
  }
  const scope = await device.popErrorScope();
  if (errors.length || !pipeline)
    return {ok: false, messages, error: errors.length ? errors[0].message : (pipelineError || String(scope && scope.message))};
  dawn.programs.push({module, pipeline, buffers: null});
  return {ok: true, program: dawn.programs.length - 1, messages};
}

function buffersFor(p, inBytes, outBytes) {
  const {device} = dawn;
  const b = p.buffers;
  if (b && b.inBytes >= inBytes && b.outBytes >= outBytes) return b;
  if (b) for (const x of [b.input, b.output, b.read, b.uniform]) x.destroy();
  const round = (n) => Math.max(16, Math.ceil(n / 16) * 16);
  const i = round(inBytes), o = round(outBytes);
  p.buffers = {
    inBytes: i, outBytes: o,
    input: device.createBuffer({size: i, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST}),
    output: device.createBuffer({size: o, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_SRC}),
    read: device.createBuffer({size: o, usage: GPUBufferUsage.MAP_READ | GPUBufferUsage.COPY_DST}),
    uniform: device.createBuffer({size: 16, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST}),
  };
  return p.buffers;
}

async function dawnRun(req) {
  if (!dawn) return {ok: false, error: dawnError || 'Dawn is not open'};
  const p = dawn.programs[req.program];
  if (!p) return {ok: false, error: `no program ${req.program}`};
  const {device} = dawn;
  const inBytes = req.inFloats * 4, outBytes = req.outFloats * 4;
  const b = buffersFor(p, inBytes, outBytes);
  if (inBytes) {
    const data = fs.readFileSync(req.inFile);
    if (data.length !== inBytes) return {ok: false, error: `input file has ${data.length} bytes, expected ${inBytes}`};
    device.queue.writeBuffer(b.input, 0, data.buffer, data.byteOffset, inBytes);
  }
  lastDeviceError = null;
  const t0 = process.hrtime.bigint();
  // One dispatch per slice that fits the workgroup-count limit; `base` offsets each.
  const perDispatch = dawn.device.limits.maxComputeWorkgroupsPerDimension * req.localSize;
  const layout = p.pipeline.getBindGroupLayout(0);
  for (let base = 0; base < req.count || (req.count === 0 && base === 0); base += perDispatch) {
    const n = Math.min(perDispatch, req.count - base);
    device.queue.writeBuffer(b.uniform, 0, new Uint32Array([req.count, req.seed >>> 0, base, 0]));
    const entries = [{binding: 2, resource: {buffer: b.uniform}}, {binding: 1, resource: {buffer: b.output}}];
    if (req.inFloats) entries.push({binding: 0, resource: {buffer: b.input}});
    const group = device.createBindGroup({layout, entries});
    const enc = device.createCommandEncoder();
    const pass = enc.beginComputePass();
    pass.setPipeline(p.pipeline);
    pass.setBindGroup(0, group);
    if (n > 0) pass.dispatchWorkgroups(Math.ceil(n / req.localSize));
    pass.end();
    device.queue.submit([enc.finish()]);
    if (req.count === 0) break;
  }
  const enc = device.createCommandEncoder();
  enc.copyBufferToBuffer(b.output, 0, b.read, 0, Math.ceil(outBytes / 4) * 4);
  device.queue.submit([enc.finish()]);
  await b.read.mapAsync(GPUMapMode.READ, 0, Math.max(4, outBytes));
  const wallNs = Number(process.hrtime.bigint() - t0);
  const out = new Uint8Array(b.read.getMappedRange(0, Math.max(4, outBytes)).slice(0, outBytes));
  b.read.unmap();
  if (lastDeviceError) return {ok: false, error: lastDeviceError};
  fs.writeFileSync(req.outFile, out);
  return {ok: true, wallNs};
}

function nagaCompile(req) {
  if (!naga) return {ok: false, error: `naga-wasm is not installed (${nagaError})`};
  let module = null, info = null;
  try {
    module = naga.parseWgsl(req.code);
    info = naga.validate(module);
    const words = naga.writeSpirv(module, info, {});
    return {ok: true, words: Array.from(words)};
  } catch (e) {
    return {ok: false, kind: e.kind || 'error', error: String(e.message || e), formatted: String(e.formatted || '')};
  } finally {
    if (info) info.free();
    if (module) module.free();
  }
}

async function handle(req) {
  switch (req.op) {
    case 'gc': { if (globalThis.gc) globalThis.gc(); return {ok: true}; }
    case 'hello': {
      await openDawn();
      return {ok: true, naga: naga ? naga.nagaVersion : null, nagaError, dawn: dawn ? adapterInfo() : null, dawnError};
    }
    case 'naga': return nagaCompile(req);
    case 'dawnLoad': return dawnLoad(req);
    case 'dawnRun': return dawnRun(req);
    default: return {ok: false, error: `unknown op ${req.op}`};
  }
}

const lines = readline.createInterface({input: process.stdin});
let queue = Promise.resolve();
lines.on('line', (line) => {
  queue = queue.then(async () => {
    let req = {};
    try {
      req = JSON.parse(line);
      if (process.env.BRDFGEN_WORKER_TRACE) process.stderr.write(`worker: ${req.op} ${req.program ?? ''} ${req.count ?? ''} ${req.inFloats ?? ''} ${req.outFloats ?? ''}\n`);
      reply(req.id, await handle(req));
    } catch (e) {
      reply(req.id, {ok: false, error: String(e && e.stack || e)});
    }
  });
});
lines.on('close', () => queue.then(() => process.exit(0)));
