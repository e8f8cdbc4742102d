// A three.js viewport: renderer, camera, lights, OrbitControls, resize handling and a render loop.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

export function createViewport(container, { background = 0xf7f7f2 } = {}) {
  // preserveDrawingBuffer lets tests and "save image" read the pixels back.
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
  container.append(renderer.domElement);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(background);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x777766, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.5);
  sun.position.set(1, 2, 1.5);
  scene.add(sun);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1e5);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.enableDamping = true;
  const view = { renderer, scene, camera, controls, container, onFrame: null };
  const resize = () => {
    const w = Math.max(container.clientWidth, 100), h = Math.max(container.clientHeight, 100);
    renderer.setSize(w, h, false);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  };
  new ResizeObserver(resize).observe(container);
  resize();
  renderer.setAnimationLoop((ms) => {
    if (view.onFrame) view.onFrame(ms);
    controls.update();
    renderer.render(scene, camera);
  });
  return view;
}

// Points the camera at a bounding box from an oblique angle above (+Y up).
export function frameBox(view, box) {
  const center = box.getCenter(new THREE.Vector3());
  const size = Math.max(box.getSize(new THREE.Vector3()).length(), 1);
  view.controls.target.copy(center);
  view.camera.position.copy(center).add(new THREE.Vector3(0.45, 0.5, 0.75).multiplyScalar(size * 0.85));
  view.camera.near = size / 1000;
  view.camera.far = size * 100;
  view.camera.updateProjectionMatrix();
}
