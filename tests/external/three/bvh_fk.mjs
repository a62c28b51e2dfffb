// three.js as an independent judge of chaoreo-cli fk: parse a BVH with three's own BVHLoader,
// play its AnimationClip through an AnimationMixer (as a three.js app would), and print the world
// position of every joint and end site at the first, middle and last frame.
//
//   node tests/external/three/bvh_fk.mjs FILE OUT.json [--frames A,B,C]
//
// Output (the same shape as tests/external/blender/import_fk.py writes):
//   {"tool": "...", "file": FILE, "frames": N, "frame_time": T,
//    "samples": [{"frame": i, "joints": {name: [x,y,z]}, "end_sites": {"<joint>_End": [x,y,z]}}]}
// Positions are in the file's units and axes; three.js keeps the BVH's Y-up axes as they are.

import { readFileSync, writeFileSync } from 'node:fs';

import { AnimationMixer, LoopOnce, REVISION, Vector3 } from 'three';
import { BVHLoader } from 'three/examples/jsm/loaders/BVHLoader.js';

function usage(message) {
  console.error(`bvh_fk.mjs: ${message}\nusage: node bvh_fk.mjs FILE OUT.json [--frames A,B,C]`);
  process.exit(2);
}

const args = process.argv.slice(2);
if (args.length < 2) usage('expected FILE and OUT.json');
const [file, out] = args;
let requestedFrames = null;
for (let i = 2; i < args.length; ++i) {
  if (args[i] === '--frames' && i + 1 < args.length) {
    requestedFrames = args[++i].split(',').map((s) => Number.parseInt(s, 10));
  } else {
    usage(`unknown argument '${args[i]}'`);
  }
}

const { skeleton, clip } = new BVHLoader().parse(readFileSync(file, 'utf8'));

// The loader keys frame i at time i * frameTime; recover both from the root's track.
const rootBone = skeleton.bones[0];
const rootTrack = clip.tracks.find((t) => t.name === `${rootBone.name}.quaternion`);
if (!rootTrack) usage(`three.js made no rotation track for the root '${rootBone.name}'`);
const times = rootTrack.times;
const frameCount = times.length;
const frameTime = frameCount > 1 ? times[1] - times[0] : 0;
const frames = requestedFrames ?? [...new Set([0, Math.floor((frameCount - 1) / 2), frameCount - 1])];

// LoopOnce + clamp: with the default LoopRepeat, time == duration wraps to frame 0.
const mixer = new AnimationMixer(rootBone);
const action = mixer.clipAction(clip);
action.setLoop(LoopOnce, 1);
action.clampWhenFinished = true;
action.play();

// End sites are bones named "ENDSITE"; report them as chaoreo does, "<joint>_End".
function endSiteName(bone) {
  return `${bone.parent.name}_End`;
}

const samples = [];
for (const frame of frames) {
  if (!(frame >= 0 && frame < frameCount)) usage(`frame ${frame} is outside 0..${frameCount - 1}`);
  mixer.setTime(times[frame]);
  rootBone.updateMatrixWorld(true);
  const joints = {};
  const endSites = {};
  for (const bone of skeleton.bones) {
    const p = bone.getWorldPosition(new Vector3());
    const xyz = [p.x, p.y, p.z];
    if (bone.name === 'ENDSITE' && bone.children.length === 0) endSites[endSiteName(bone)] = xyz;
    else joints[bone.name] = xyz;
  }
  samples.push({ frame, joints, end_sites: endSites });
}

writeFileSync(
  out,
  JSON.stringify(
    { tool: `three.js r${REVISION} BVHLoader`, file, frames: frameCount, frame_time: frameTime, samples },
    null,
    1,
  ),
);
