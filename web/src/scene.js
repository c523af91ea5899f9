// The machine in 3D: one robot per run from the URDF (three.js and
// urdf-loader), a ghost of the reference pose, the cable, the panel and its
// sway. The URDF is z-up; the scene is three.js's y-up.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

const kWinchJoint = 'winch_link_to_basket_crane_link';
const kHookLink = 'winch_link';
const kCraneLink = 'basket_crane_link';
export const kTipLink = 'armFork_link';

function parseRobot(urdf) {
  const loader = new URDFLoader();
  loader.parseCollision = false;
  const robot = loader.parse(urdf);
  // Show what was recorded, even past a limit (a limit is the twin's to keep).
  for (const joint of Object.values(robot.joints)) joint.ignoreLimits = true;
  return robot;
}

/** The ghost: the same robot, see-through, drawn over the real one. */
function ghostOf(robot) {
  const material = new THREE.MeshBasicMaterial({
    color: 0x3d7bff,
    transparent: true,
    opacity: 0.22,
    depthWrite: false,
  });
  robot.traverse((o) => {
    if (o.isMesh) o.material = material;
  });
  return robot;
}

/** A text label that always faces the camera. */
function label(text) {
  const canvas = document.createElement('canvas');
  canvas.width = 512;
  canvas.height = 64;
  const g = canvas.getContext('2d');
  g.font = '600 34px system-ui, sans-serif';
  g.fillStyle = '#1d2329';
  g.textAlign = 'center';
  g.textBaseline = 'middle';
  g.fillText(text, 256, 32);
  const sprite = new THREE.Sprite(new THREE.SpriteMaterial({ map: new THREE.CanvasTexture(canvas) }));
  sprite.scale.set(8, 1, 1);
  return sprite;
}

/** One run's machine: robot, optional ghost, cable and panel. */
class Machine {
  constructor(urdf, panel, offsetY, withGhost, name) {
    this.group = new THREE.Group();
    this.group.position.set(0, 0, offsetY);  // side by side across the scene
    if (name) {
      const tag = label(name);
      tag.position.set(0, 6, 0);  // above the turret
      this.group.add(tag);
    }
    this.robot = parseRobot(urdf);
    this.robot.rotation.x = -Math.PI / 2;     // z-up URDF in a y-up scene
    this.group.add(this.robot);
    this.ghost = withGhost ? ghostOf(parseRobot(urdf)) : null;
    if (this.ghost) {
      this.ghost.rotation.x = -Math.PI / 2;
      this.group.add(this.ghost);
    }
    // The cable: from the winch joint's origin to the hook.
    const cableGeometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
    this.cable = new THREE.Line(cableGeometry, new THREE.LineBasicMaterial({ color: 0x222222 }));
    this.group.add(this.cable);
    // The panel hangs below the hook (a child of it, so it swings with it).
    const size = panel.size_m;
    this.panel = new THREE.Mesh(
      new THREE.BoxGeometry(size[0], size[1], size[2]),
      new THREE.MeshStandardMaterial({ color: 0xd9dde2, roughness: 0.8 }),
    );
    this.panel.position.set(0, 0, -panel.hook_to_panel_centre_m);
    this.panel.visible = false;
    const hook = this.robot.links[kHookLink];
    if (hook) hook.add(this.panel);
    this.saturatedMaterial = new THREE.MeshStandardMaterial({ color: 0xe0301e, emissive: 0x600000 });
    this.originalMaterials = new Map();
  }

  /** Sets every joint; `swing` = [about x, about y] of the cable top, or null. */
  setPose(robot, joints, swing) {
    for (const [name, value] of Object.entries(joints)) {
      const joint = robot.joints[name];
      if (joint) joint.setJointValue(value);
    }
    const winch = robot.joints[kWinchJoint];
    if (winch && swing) {
      // The twin's swing turns the cable about the cable frame's x, then y,
      // at the cable's top: rotate the winch joint's frame there and move
      // the hook along the rotated axis.
      const q = winch.jointValue[0];
      const r = new THREE.Quaternion().setFromEuler(new THREE.Euler(swing[0], swing[1], 0, 'XYZ'));
      winch.quaternion.copy(winch.origQuaternion).multiply(r);
      const along = winch.axis.clone().applyQuaternion(winch.quaternion).multiplyScalar(q);
      winch.position.copy(winch.origPosition).add(along);
    }
  }

  update(joints, refJoints, swing, payloadKg, saturatedLinks) {
    this.setPose(this.robot, joints, swing);
    if (this.ghost) {
      this.ghost.visible = refJoints !== null;
      if (refJoints) this.setPose(this.ghost, refJoints, null);
    }
    this.panel.visible = payloadKg > 0;
    // Saturated axes: their moving link drawn in red.
    for (const [link, saturated] of saturatedLinks) this.highlight(link, saturated);
    this.group.updateMatrixWorld(true);
    const winch = this.robot.joints[kWinchJoint];
    const hook = this.robot.links[kHookLink];
    if (winch && hook) {
      const top = winch.parent.localToWorld(winch.origPosition.clone());
      const bottom = hook.getWorldPosition(new THREE.Vector3());
      this.cable.geometry.setFromPoints([this.group.worldToLocal(top), this.group.worldToLocal(bottom)]);
    }
  }

  highlight(linkName, on) {
    const link = this.robot.links[linkName];
    if (!link) return;
    link.children.forEach((c) => {
      c.traverse((o) => {
        if (!o.isMesh || o === this.panel) return;
        if (!this.originalMaterials.has(o)) this.originalMaterials.set(o, o.material);
        o.material = on ? this.saturatedMaterial : this.originalMaterials.get(o);
      });
    });
  }

  /** A link's origin in the URDF's base frame (z up) [m]. */
  linkPosition(name) {
    const link = this.robot.links[name];
    const world = link.getWorldPosition(new THREE.Vector3());
    const local = this.robot.worldToLocal(world);
    return [local.x, local.y, local.z];
  }
}

export class Scene {
  constructor(container, urdf, panel, runs) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setClearColor(0xf4f6f8);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f96, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(20, 40, 25);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(80, 40, 0x9aa3ad, 0xd0d5da);
    this.scene.add(grid);
    // Two or more runs stand side by side, each labelled with its run.
    this.machines = runs.map(
      (run, i) => new Machine(urdf, panel, -i * 16, run.refPose !== null, runs.length > 1 ? run.name : ''),
    );
    for (const m of this.machines) this.scene.add(m.group);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.1, 500);
    // Framing the whole reach (20 m out, 22 m up) of every machine shown.
    const middle = -8 * (runs.length - 1);
    this.camera.position.set(26, 19, 30 + middle);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.set(4, 8, middle);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 800;
    const h = this.container.clientHeight || 450;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /**
   * Where a machine is on the page: its bounding box projected onto the
   * canvas, in CSS pixels of the viewport ({x0, y0, x1, y1}), clipped to the
   * canvas. A test looks there in a screenshot.
   */
  machineBox(machine = 0) {
    this.render();
    const box = new THREE.Box3().setFromObject(this.machines[machine].robot);
    const rect = this.renderer.domElement.getBoundingClientRect();
    let x0 = Infinity;
    let y0 = Infinity;
    let x1 = -Infinity;
    let y1 = -Infinity;
    for (let i = 0; i < 8; ++i) {
      const p = new THREE.Vector3(
        i & 1 ? box.max.x : box.min.x,
        i & 2 ? box.max.y : box.min.y,
        i & 4 ? box.max.z : box.min.z,
      ).project(this.camera);
      const x = ((p.x + 1) / 2) * rect.width;
      const y = ((1 - p.y) / 2) * rect.height;
      x0 = Math.min(x0, x);
      x1 = Math.max(x1, x);
      y0 = Math.min(y0, y);
      y1 = Math.max(y1, y);
    }
    return {
      x0: rect.left + Math.max(0, Math.floor(x0)),
      y0: rect.top + Math.max(0, Math.floor(y0)),
      x1: rect.left + Math.min(rect.width, Math.ceil(x1)),
      y1: rect.top + Math.min(rect.height, Math.ceil(y1)),
    };
  }
}
