// The hand: the WebXR Input Profiles' skinned generic hand (models/, MIT,
// docs/WEB_VIEW.md), left.glb or right.glb, loaded with three.js's GLTFLoader,
// its bones turned by the 15 joint angles. Angles arrive in the joint CSV
// order (thumb_cmc thumb_mcp thumb_ip, then mcp pip dip for index, middle,
// ring, little), degrees, flexion positive, as the BVH export has them
// (host_tools/glovectl/recording_writer.cpp). Touch or mouse orbits.
//
// The model's bones follow the WebXR joint convention: -Z along the bone
// towards the tip, +Y out of the back of the hand, so a joint flexes about its
// parent bone's X axis. The file keeps every bone as a direct child of the
// armature; they are chained here (keeping where they are) so that a turn at
// the knuckle carries the finger.
//
// An angle is the bone's bend against its parent bone, measured in the
// parent's flexion plane from where the bones are (joint positions), so 0 is a
// straight finger whatever the model's resting curl; the thumb's CMC turns
// the thumb's metacarpal about its own resting X axis, 0 where the model has it.
// flexions() measures the angles back from the bones' world matrices (the
// page's read-only window.__handState, checked against the BVH export by
// web/test/hand.test.mjs).
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const DEG = Math.PI / 180;
const FINGERS = ['index', 'middle', 'ring', 'pinky'];
// Each finger's bones, knuckle to tip (the model's names).
const CHAINS = [
  ['thumb-metacarpal', 'thumb-phalanx-proximal', 'thumb-phalanx-distal', 'thumb-tip'],
  ...FINGERS.map((f) => ['metacarpal', 'phalanx-proximal', 'phalanx-intermediate',
    'phalanx-distal', 'tip'].map((b) => `${f}-finger-${b}`)),
];
// Joint j (CSV order): the bone it turns, as [chain, index in the chain]. The
// thumb's three joints turn its metacarpal, proximal and distal phalanges; a
// finger's MCP, PIP and DIP its proximal, intermediate and distal phalanges.
const JOINT_BONES = [[0, 0], [0, 1], [0, 2],
  ...[1, 2, 3, 4].flatMap((c) => [[c, 1], [c, 2], [c, 3]])];

const SKIN = new THREE.MeshStandardMaterial({ color: 0xe0ac8a, roughness: 0.65 });
const v = () => new THREE.Vector3();
const xAxisOf = (m) => v().setFromMatrixColumn(m, 0).normalize();
const positionOf = (o) => v().setFromMatrixPosition(o.matrixWorld);

// The signed turn from u to w about `axis` (both projected on the plane
// normal to it), flexion positive: a turn about +X moves -Z towards +Y, the
// back of the hand, so flexion is the negative turn.
function flexionAbout(axis, u, w) {
  const a = u.clone().projectOnPlane(axis).normalize();
  const b = w.clone().projectOnPlane(axis).normalize();
  return -Math.atan2(axis.dot(a.clone().cross(b)), a.dot(b)) / DEG;
}

export class Hand {
  constructor(container, side = 'right') {
    this.container = container;
    const w = container.clientWidth, h = container.clientHeight;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.setSize(w, h);
    this.renderer.setClearColor(0xdde3e8);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, w / h, 0.01, 5);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 2.0);
    sun.position.set(0.3, 0.6, 0.5);
    this.scene.add(sun);
    // Orbit by a finger's drag (two fingers zoom), or the mouse; the page
    // still scrolls outside the hand.
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.enablePan = false;
    this.controls.addEventListener('change', () => this.render());
    // The box follows the window (a phone turned, a narrow layout).
    new ResizeObserver(() => this.resize()).observe(container);
    this.angles = null;
    this.model = null;
    this.side = null;
    this.setSide(side);
  }

  // Loads the side's model (once per side); resolves when it is drawn.
  setSide(side) {
    if (side === this.side) return this.loaded;
    this.side = side;
    this.loaded = new GLTFLoader().loadAsync(`/models/${side}.glb`).then((gltf) => {
      if (this.side !== side) return;
      if (this.model) this.scene.remove(this.model.root);
      this.model = rig(gltf.scene);
      gltf.scene.traverse((o) => { if (o.isMesh) o.material = SKIN; });
      this.scene.add(this.model.root);
      this.frame();
      if (this.angles) this.setAngles(this.angles);
      this.render();
    });
    return this.loaded;
  }

  // The camera on the palm side, the whole hand in view (the model is in metres).
  frame() {
    const box = new THREE.Box3().setFromObject(this.model.root);
    const c = box.getCenter(v()), size = box.getSize(v()).length();
    const palm = this.model.palmNormal();
    this.camera.position.copy(c).addScaledVector(palm, 1.25 * size);
    this.camera.up.copy(this.model.fingersUp());
    this.controls.target.copy(c);
    this.controls.update();
  }

  setAngles(a) {
    this.angles = a;
    if (!this.model) return;
    const m = this.model;
    for (let j = 0; j < JOINT_BONES.length && j < a.length; ++j) {
      const [c, k] = JOINT_BONES[j];
      const r = m.rest[c][k];
      // A turn about the axis in the bone's parent's frame, by what the
      // resting bend lacks: the measured bend is then a[j] exactly.
      const turn = new THREE.Quaternion().setFromAxisAngle(r.axis, -(a[j] - r.bend) * DEG);
      m.chains[c][k].quaternion.copy(turn.multiply(r.quaternion));
    }
  }

  // The 15 angles as the bones are now (world matrices), joint CSV order.
  flexions() {
    if (!this.model) return null;
    this.model.root.updateMatrixWorld(true);
    return JOINT_BONES.map(([c, k]) => this.model.bend(c, k));
  }

  // Where the joints are now (world, metres): the wrist, then per finger
  // (thumb first) its bones' origins knuckle to tip.
  points() {
    if (!this.model) return null;
    this.model.root.updateMatrixWorld(true);
    const at = (o) => positionOf(o).toArray();
    return { wrist: at(this.model.wrist), chains: this.model.chains.map((ch) => ch.map(at)) };
  }

  resize() {
    const w = this.container.clientWidth, h = this.container.clientHeight;
    if (!w || !h) return;  // hidden
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}

// Chains the model's bones and measures their resting bends.
function rig(root) {
  const bone = (name) => {
    const b = root.getObjectByName(name);
    if (!b) throw new Error(`hand model: no bone ${name}`);
    return b;
  };
  root.updateMatrixWorld(true);
  const wrist = bone('wrist');
  const chains = CHAINS.map((names) => names.map(bone));
  for (const chain of chains) {
    wrist.attach(chain[0]);  // attach keeps the world transform (the skin's bind)
    for (let k = 1; k < chain.length; ++k) chain[k - 1].attach(chain[k]);
  }
  root.updateMatrixWorld(true);
  const dir = (c, k) => positionOf(chains[c][k + 1]).sub(positionOf(chains[c][k]));
  const model = {
    root, wrist, chains,
    // Bone k of chain c against its parent: the finger joints about the
    // parent's X axis, the thumb's CMC about its own resting X axis.
    bend(c, k) {
      if (k === 0) {
        const r = this.rest[c][0];
        const toWorld = new THREE.Matrix3().setFromMatrix4(wrist.matrixWorld);
        const axis = r.axis.clone().applyMatrix3(toWorld).normalize();
        return flexionAbout(axis, r.dir.clone().applyMatrix3(toWorld), dir(c, 0));
      }
      return flexionAbout(xAxisOf(chains[c][k - 1].matrixWorld), dir(c, k - 1), dir(c, k));
    },
    palmNormal: () => v().setFromMatrixColumn(wrist.matrixWorld, 1).normalize().negate(),
    fingersUp: () => dir(2, 0).normalize(),
  };
  // Resting state: each bone's local rotation, its parent-frame turn axis and
  // its bend; for the thumb's metacarpal its resting direction in the wrist's frame.
  model.rest = chains.map((chain, c) => chain.slice(0, -1).map((b, k) => {
    const r = { quaternion: b.quaternion.clone() };
    if (k === 0) {
      r.axis = v().set(1, 0, 0).applyQuaternion(b.quaternion);  // its own X, in the wrist's frame
      const toWrist = new THREE.Matrix3().setFromMatrix4(wrist.matrixWorld).invert();
      r.dir = dir(c, 0).applyMatrix3(toWrist);
      r.bend = 0;
    } else {
      r.axis = v().set(1, 0, 0);  // the parent's X in the parent's own frame
      r.bend = model.bend(c, k);
    }
    return r;
  }));
  // A finger's metacarpal stays as the model has it (the glove has no joint there).
  return model;
}
