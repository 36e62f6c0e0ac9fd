// The hand: a palm and five chains of segments, one three.js Group per joint.
// Angles arrive in the joint CSV order (thumb_cmc thumb_mcp thumb_ip, then
// mcp pip dip for index, middle, ring, little), degrees, flexion positive.
// Finger joints bend about their local x axis towards the palm; the thumb's
// CMC is a rotation of the whole thumb about an oblique axis (opposition:
// the thumb swings across the palm), its MCP and IP bend like finger joints.
import * as THREE from 'three';

const DEG = Math.PI / 180;
// Segment lengths (cm, an adult hand), x offset of the knuckle on the palm.
const FINGERS = [
  { x: -2.7, lengths: [4.2, 2.6, 2.0] },  // index
  { x: -0.9, lengths: [4.6, 2.9, 2.1] },  // middle
  { x: 0.9, lengths: [4.3, 2.7, 2.0] },   // ring
  { x: 2.6, lengths: [3.5, 2.1, 1.9] },   // little
];
const THUMB = { lengths: [3.8, 3.0, 2.4] };
// Axis of the CMC rotation in the thumb base's frame (towards the palm and across it).
const CMC_AXIS = new THREE.Vector3(1, 0, 0.55).normalize();

function segment(length, radius, material) {
  const mesh = new THREE.Mesh(new THREE.CapsuleGeometry(radius, length - 2 * radius, 4, 10), material);
  mesh.position.y = length / 2;
  return mesh;
}

export class Hand {
  // mirrored: a left hand (the right hand's model reflected across its
  // middle finger: the thumb on the other side).
  constructor(container, mirrored = false) {
    this.container = container;
    const w = container.clientWidth, h = container.clientHeight;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setSize(w, h);
    this.renderer.setClearColor(0xdde3e8);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(35, w / h, 1, 200);
    this.camera.position.set(16, 11, -33);  // the palm side, a little from above
    this.camera.lookAt(0, 5.5, 0);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 2.0);
    sun.position.set(10, 20, -15);
    this.scene.add(sun);

    const skin = new THREE.MeshStandardMaterial({ color: 0xe0ac8a, roughness: 0.7 });
    const nail = new THREE.MeshStandardMaterial({ color: 0xc98f73, roughness: 0.6 });
    this.root = new THREE.Group();
    this.root.rotation.x = -0.25;
    this.setMirrored(mirrored);
    this.scene.add(this.root);
    const palm = new THREE.Mesh(new THREE.BoxGeometry(7.6, 8.5, 2.4), skin);
    palm.position.y = 0;
    this.root.add(palm);

    this.joints = [];  // 15 entries, joint CSV order
    // Thumb: base at the palm's lower radial corner, pointing up and out.
    const base = new THREE.Group();
    base.position.set(-3.4, -2.8, 0.3);
    base.rotation.z = 0.75;
    this.root.add(base);
    const cmc = new THREE.Group();
    base.add(cmc);
    this.joints.push({ group: cmc, kind: 'cmc' });
    let parent = cmc;
    THUMB.lengths.forEach((len, k) => {
      parent.add(segment(len, k === 0 ? 1.0 : 0.85, k === 2 ? nail : skin));
      if (k === 2) return;
      const g = new THREE.Group();
      g.position.y = len;
      parent.add(g);
      this.joints.push({ group: g, kind: 'flex' });
      parent = g;
    });
    for (const f of FINGERS) {
      let p = new THREE.Group();
      p.position.set(f.x, 4.25, 0);
      this.root.add(p);
      f.lengths.forEach((len, k) => {
        this.joints.push({ group: p, kind: 'flex' });
        p.add(segment(len, 0.8 - 0.07 * k, k === 2 ? nail : skin));
        if (k === 2) return;
        const g = new THREE.Group();
        g.position.y = len;
        p.add(g);
        p = g;
      });
    }
  }

  setAngles(a) {
    for (let j = 0; j < this.joints.length && j < a.length; ++j) {
      const { group, kind } = this.joints[j];
      if (kind === 'cmc') group.quaternion.setFromAxisAngle(CMC_AXIS, -a[j] * DEG);
      else group.rotation.x = -a[j] * DEG;  // towards the palm (-z)
    }
  }

  // A left hand is the right one reflected (three.js flips the faces' winding
  // for a negative scale, so it still renders outside in).
  setMirrored(m) { this.root.scale.x = m ? -1 : 1; }

  // After the container changed size (a second hand joined the page).
  resize() {
    const w = this.container.clientWidth, h = this.container.clientHeight;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  render() { this.renderer.render(this.scene, this.camera); }
}
