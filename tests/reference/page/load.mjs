// GLTFLoader with every decoder three ships wired in, from node_modules/three (no network):
// KHR_draco_mesh_compression (the wasm decoder of examples/jsm/libs/draco/gltf), EXT_meshopt_compression
// (examples/jsm/libs/meshopt_decoder), KHR_texture_basisu (KTX2Loader with examples/jsm/libs/basis).
// KHR_texture_transform, KHR_mesh_quantization, EXT_texture_webp, KHR_materials_* are built into GLTFLoader.
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { DRACOLoader } from 'three/addons/loaders/DRACOLoader.js';
import { KTX2Loader } from 'three/addons/loaders/KTX2Loader.js';
import { MeshoptDecoder } from 'three/addons/libs/meshopt_decoder.module.js';

const libs = '/ref/node_modules/three/examples/jsm/libs/';

// One loader per renderer (KTX2Loader asks the renderer which compressed formats it can upload).
export function makeLoader(renderer) {
  const draco = new DRACOLoader().setDecoderPath(libs + 'draco/gltf/').setDecoderConfig({ type: 'wasm' });
  const ktx2 = new KTX2Loader().setTranscoderPath(libs + 'basis/').detectSupport(renderer);
  return new GLTFLoader().setDRACOLoader(draco).setKTX2Loader(ktx2).setMeshoptDecoder(MeshoptDecoder);
}

// Loads the file's default scene (its `scene`, else scene 0, as GLTFLoader and breach both pick).
export async function loadScene(loader, url) {
  const gltf = await loader.loadAsync(url);
  if (!gltf.scene) throw new Error('the file has no scene');
  gltf.scene.updateMatrixWorld(true);
  return gltf.scene;
}
