#!/usr/bin/env node
// What real consumers see in files Coons exported, one JSON object per file and line on stdout:
//   node inspect.mjs validate FILE.(gltf|glb)...   Khronos glTF-Validator's issue counts/codes
//   node inspect.mjs three FILE.(gltf|glb|3mf|obj|stl|ply)...  three.js's loader (GLTFLoader,
//       3MFLoader, OBJLoader with MTLLoader for its mtllib, STLLoader, PLYLoader): triangles,
//       world bounding box, node names, and per material its name, colour (linear, as three.js
//       stores it), opacity and triangle count; for OBJ also its material libraries
// A file the tool fails on gives {"error": "..."}. Exit 0 when the tools ran, 2 on bad usage.
import {readFileSync} from 'node:fs';
import {readFile} from 'node:fs/promises';
import {createRequire} from 'node:module';
import {basename, dirname, resolve} from 'node:path';
import {pathToFileURL, fileURLToPath} from 'node:url';

const [mode, ...files] = process.argv.slice(2);
if (!['validate', 'three'].includes(mode) || files.length === 0) {
  console.error('usage: node inspect.mjs (validate|three) FILE...');
  process.exit(2);
}

function fail(message) {
  throw new Error(message);
}

async function validate(file) {
  const validator = createRequire(import.meta.url)('gltf-validator');
  const report = await validator.validateBytes(new Uint8Array(readFileSync(file)), {
    uri: basename(file),
    maxIssues: 0,
    writeTimestamp: false,
    externalResourceFunction: (uri) =>
      readFile(resolve(dirname(file), decodeURIComponent(uri))).then((b) => new Uint8Array(b)),
  });
  const is = report.issues;
  return {
    errors: is.numErrors,
    warnings: is.numWarnings,
    infos: is.numInfos,
    hints: is.numHints,
    messages: is.messages.map((m) => `${m.code} ${m.pointer ?? ''} ${m.message}`),
  };
}

// three.js's loaders are written for browsers. Node 20 has fetch (not for file: URLs),
// TextDecoder and Blob, but no DOMParser (3MFLoader parses XML with it), no ProgressEvent
// (FileLoader reports progress with it) and no `self`.
async function installShims() {
  const {DOMParser} = await import('linkedom');
  globalThis.DOMParser = DOMParser;
  globalThis.self ??= globalThis;
  globalThis.ProgressEvent ??= class ProgressEvent extends Event {
    constructor(type, init = {}) {
      super(type);
      Object.assign(this, {lengthComputable: false, loaded: 0, total: 0}, init);
    }
  };
  const realFetch = globalThis.fetch;
  // GLTFLoader fetches a .gltf's external .bin through FileLoader.
  globalThis.fetch = async (input, init) => {
    const url = typeof input === 'string' ? input : input.url;
    if (url.startsWith('file:')) {
      const bytes = await readFile(fileURLToPath(url));
      return new Response(bytes, {status: 200});
    }
    return realFetch(input, init);
  };
}

function summarize(root) {
  const THREE = globalThis.THREE_MODULE;
  root.updateMatrixWorld(true);
  const box = new THREE.Box3().setFromObject(root);
  const materials = new Map();
  const names = [];
  let triangles = 0;
  root.traverse((o) => {
    if (o.name) names.push(o.name);
    if (!o.isMesh) return;
    const g = o.geometry;
    const count = g.index ? g.index.count / 3 : g.attributes.position.count / 3;
    const mats = Array.isArray(o.material) ? o.material : [o.material];
    const groups = g.groups.length > 0 ? g.groups : [{start: 0, count: count * 3, materialIndex: 0}];
    for (const grp of groups) {
      const m = mats[grp.materialIndex ?? 0];
      const key = m.uuid;
      const entry = materials.get(key) ?? {
        name: m.name,
        color: m.color ? [m.color.r, m.color.g, m.color.b] : null,
        opacity: m.opacity,
        transparent: m.transparent,
        triangles: 0,
      };
      entry.triangles += grp.count / 3;
      materials.set(key, entry);
    }
    triangles += count;
  });
  return {
    triangles,
    min: box.min.toArray(),
    max: box.max.toArray(),
    names,
    materials: [...materials.values()],
  };
}

async function three(file) {
  const bytes = readFileSync(file);
  const data = bytes.buffer.slice(bytes.byteOffset, bytes.byteOffset + bytes.byteLength);
  const lower = file.toLowerCase();
  if (lower.endsWith('.gltf') || lower.endsWith('.glb')) {
    const {GLTFLoader} = await import('three/examples/jsm/loaders/GLTFLoader.js');
    const base = pathToFileURL(dirname(resolve(file)) + '/').href;
    const gltf = await new Promise((ok, bad) => new GLTFLoader().parse(data, base, ok, bad));
    const out = summarize(gltf.scene);
    out.cameras = gltf.cameras.length;
    let lights = 0;
    gltf.scene.traverse((o) => (lights += o.isLight ? 1 : 0));
    out.lights = lights;
    return out;
  }
  if (lower.endsWith('.3mf')) {
    const {ThreeMFLoader} = await import('three/examples/jsm/loaders/3MFLoader.js');
    const group = new ThreeMFLoader().parse(data);
    if (!group) fail('3MFLoader returned nothing');
    return summarize(group);
  }
  if (lower.endsWith('.obj')) return obj(file, bytes.toString('utf8'));
  if (lower.endsWith('.stl') || lower.endsWith('.ply')) {
    const {STLLoader} = await import('three/examples/jsm/loaders/STLLoader.js');
    const {PLYLoader} = await import('three/examples/jsm/loaders/PLYLoader.js');
    const geometry = (lower.endsWith('.stl') ? new STLLoader() : new PLYLoader()).parse(data);
    const THREE = globalThis.THREE_MODULE;
    const out = summarize(new THREE.Mesh(geometry, new THREE.MeshBasicMaterial()));
    out.vertexColors = geometry.hasAttribute('color');
    return out;
  }
  fail('unknown extension');
}

// OBJLoader only lists an OBJ's mtllib records; as in a viewer, the first library (relative to
// the OBJ's folder) is parsed with MTLLoader and given to a second OBJLoader pass.
async function obj(file, text) {
  const {OBJLoader} = await import('three/examples/jsm/loaders/OBJLoader.js');
  const {MTLLoader} = await import('three/examples/jsm/loaders/MTLLoader.js');
  const libraries = new OBJLoader().parse(text).materialLibraries;
  const loader = new OBJLoader();
  if (libraries.length > 0) {
    const mtl = readFileSync(resolve(dirname(file), libraries[0]), 'utf8');
    const creator = new MTLLoader().parse(mtl, '');
    creator.preload();
    loader.setMaterials(creator);
  }
  const out = summarize(loader.parse(text));
  out.materialLibraries = libraries;
  return out;
}

if (mode === 'three') {
  await installShims();
  globalThis.THREE_MODULE = await import('three');
}
for (const file of files) {
  try {
    console.log(JSON.stringify(mode === 'validate' ? await validate(file) : await three(file)));
  } catch (e) {
    console.log(JSON.stringify({error: `${file}: ${mode} failed: ${e?.stack ?? e}`}));
  }
}
