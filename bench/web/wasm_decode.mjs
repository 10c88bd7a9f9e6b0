// SPDX-License-Identifier: Apache-2.0
// Times the WebAssembly decoder (build/web/ddcodec-wasm.*) on one .ddm stream under Node.js,
// which runs WebAssembly with the same engine as Chromium (V8). Prints one JSON line of medians
// over --repeat runs, in milliseconds:
//   instantiate  compiling and instantiating the module (the browser does it once per page)
//   open         parse, validate and solve (FrameDecoder::Open)
//   first_frame  synthesizing frame 0
//   all_frames   synthesizing every frame, one at a time as a player would
//   first_frame_latency = instantiate + open + first_frame (what a viewer waits for, fetch aside)
//   decode       open + all_frames (comparable with native dddec, without its file writing)
// Usage: node wasm_decode.mjs WEB_DIR STREAM.ddm [--repeat N]
import {readFileSync} from 'node:fs';
import {createRequire} from 'node:module';
import {join, resolve} from 'node:path';

const args = process.argv.slice(2);
const repeatAt = args.indexOf('--repeat');
const repeat = repeatAt >= 0 ? Number(args.splice(repeatAt, 2)[1]) : 5;
if (args.length !== 2 || !(repeat >= 1)) {
  console.error('usage: node wasm_decode.mjs WEB_DIR STREAM.ddm [--repeat N]');
  process.exit(1);
}
const webDir = resolve(args[0]);
const createDDCodecWasm = createRequire(import.meta.url)(join(webDir, 'ddcodec-wasm.js'));
const wasmBinary = readFileSync(join(webDir, 'ddcodec-wasm.wasm'));
const stream = readFileSync(args[1]);

const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const runs = {instantiate: [], open: [], first_frame: [], all_frames: []};
let checksum = 0;
for (let run = 0; run < repeat; ++run) {
  let t = performance.now();
  const wasm = await createDDCodecWasm({wasmBinary});
  runs.instantiate.push(performance.now() - t);

  const address = wasm._malloc(stream.length);
  wasm.HEAPU8.set(stream, address);
  const decoder = new wasm.Decoder();
  t = performance.now();
  const error = decoder.open(address, stream.length);
  runs.open.push(performance.now() - t);
  wasm._free(address);
  if (error !== '') {
    console.error(args[1] + ': ' + error);
    process.exit(3);
  }

  t = performance.now();
  for (let f = 0; f < decoder.numFrames(); ++f) {
    const frameError = decoder.frame(f);
    if (frameError !== '') {
      console.error(args[1] + ': frame ' + f + ': ' + frameError);
      process.exit(3);
    }
    if (f === 0) runs.first_frame.push(performance.now() - t);
    checksum += decoder.positions()[0];  // keeps the work observable
  }
  runs.all_frames.push(performance.now() - t);
  decoder.delete();
}

const result = {frames: 0, vertices: 0, repeat};
{
  const wasm = await createDDCodecWasm({wasmBinary});
  const address = wasm._malloc(stream.length);
  wasm.HEAPU8.set(stream, address);
  const decoder = new wasm.Decoder();
  decoder.open(address, stream.length);
  result.frames = decoder.numFrames();
  result.vertices = decoder.numVertices();
}
for (const [name, values] of Object.entries(runs)) result[name] = median(values);
result.first_frame_latency = result.instantiate + result.open + result.first_frame;
result.decode = result.open + result.all_frames;
result.checksum = checksum;
console.log(JSON.stringify(result));
