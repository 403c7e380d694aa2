// The 3D view: the robot from its URDF (the server sends the text that `hexapose export urdf`
// writes, so the page draws the robot file's own geometry), the ground, each foot's contact
// point, the support polygon, the COG's ground projection and the stance footholds.
// Frames: the robot's world W is z up (as the URDF); three.js is y up, so everything of W
// hangs under one group turned -90 deg about x.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import URDFLoader from 'urdf-loader';

// the most pixels the drawing buffer holds (about 640 x 480): measured with software WebGL
// (docs/serve.md, "Speed"), where the time of a frame grows with the pixels filled
const MAX_PIXELS = 320000;

// urdf-loader makes its primitives' spheres of 30 x 30 segments (1 800 triangles) and its
// cylinders of 30: with software WebGL a frame's time beyond its pixels is its triangles (the
// robot's 12 600 of a frame's 14 800 took about half of it at the smallest buffer, docs/serve.md
// "Speed"), and a foot 10 mm across shows no facet at 12 x 8
function coarsen(root) {
  root.traverse((o) => {
    const g = o.geometry;
    if (!g || !g.parameters) return;
    if (g.type === 'SphereGeometry' && g.parameters.widthSegments > 12) {
      o.geometry = new THREE.SphereGeometry(g.parameters.radius, 12, 8); g.dispose();
    } else if (g.type === 'CylinderGeometry' && g.parameters.radialSegments > 16) {
      const q = g.parameters;
      o.geometry = new THREE.CylinderGeometry(q.radiusTop, q.radiusBottom, q.height, 16); g.dispose();
    }
  });
}

export class Scene {
  constructor(canvas) {
    this.canvas = canvas;
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, powerPreference: 'high-performance' });
    this.renderer.setPixelRatio(1); // software WebGL on a robot's computer: one sample a pixel
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xdfe6ec);
    this.camera = new THREE.PerspectiveCamera(45, 1, 0.01, 50);
    this.controls = new OrbitControls(this.camera, canvas);
    // follow: the camera's target glides to the body (the body stays centred); off, the camera
    // stays where it is put
    this.following = true;
    this.follow = new THREE.Vector3(0, 0, 0.12); // the body's centre in W
    this.resetCamera();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8899aa, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, 2, 1.5);
    this.scene.add(sun);
    this.world = new THREE.Group(); // W, z up
    this.world.rotation.x = -Math.PI / 2;
    this.scene.add(this.world);
    const ground = new THREE.Mesh(new THREE.PlaneGeometry(20, 20),
      new THREE.MeshLambertMaterial({ color: 0xc9cdc4 }));
    ground.position.z = -0.0005;
    this.world.add(ground);
    // 0.1 m cells, 6 m across, moved in whole metres with the body (a fine grid to the horizon
    // only shimmers)
    const grid = new THREE.GridHelper(6, 60, 0x888888, 0xaaaaaa);
    this.grid = grid;
    grid.rotation.x = Math.PI / 2; // the helper lies in x-z; W's ground is x-y
    grid.position.z = 0.0005;
    this.world.add(grid);
    this.robot = null;
    this.markers = [];
    this.footholds = [];
    this.rollLines = [];
    const polyGeom = new THREE.BufferGeometry();
    polyGeom.setAttribute('position', new THREE.BufferAttribute(new Float32Array(3 * 16), 3));
    this.polygon = new THREE.LineLoop(polyGeom, new THREE.LineBasicMaterial({ color: 0x1565c0 }));
    this.polygon.frustumCulled = false;
    this.world.add(this.polygon);
    this.cog = new THREE.Mesh(new THREE.CylinderGeometry(0.008, 0.008, 0.002, 24),
      new THREE.MeshBasicMaterial({ color: 0xd32f2f }));
    this.cog.rotation.x = Math.PI / 2;
    this.world.add(this.cog);
    this._m = new THREE.Matrix4();
    this.scale = 1; // the drawing buffer's pixels per CSS pixel (setScale)
    this.maxPixels = MAX_PIXELS; // the docs' screenshots are taken at every pixel
    this.resize();
    // the canvas fills its box at every size: its box changes with the window and with the
    // panel beside it (a scroll bar), so it is watched, not only the window
    new ResizeObserver(() => this.resize()).observe(canvas);
  }

  // the camera back to where it starts: behind and to the right of the body, looking at it
  resetCamera() {
    const f = this.follow;
    const target = new THREE.Vector3(f.x, f.z, -f.y); // three.js is y up
    this.controls.target.copy(target);
    this.camera.position.copy(target).add(new THREE.Vector3(1.0, 0.6, 1.15));
    this.controls.update();
  }

  setFollowing(on) {
    this.following = !!on;
  }

  // software WebGL is bound by the pixels it fills: below 40 frames a second the view is drawn
  // at fewer pixels (down to a fifth of a side) and scaled up by the browser; above 55, at more
  // again. 40, not 30: a state frame waits for the frame being drawn, so the frame time is most
  // of the command-to-motion latency the page shows (at 34 fps: 46 of 52 ms)
  // from the frame rate measured over the last second while frames stream in: below 40 the
  // pixels are cut in proportion to the shortfall (the time of a frame is mostly its pixels:
  // a frame's time = fixed + per pixel; at most halved a second), above 55 raised by 15 %
  adapt(fps) {
    const r = this.scale;
    const next = fps < 40 ? r * Math.sqrt(Math.max(0.5, fps / 40)) : fps > 55 ? r * 1.15 : r;
    if (Math.abs(next - r) > 1e-3) this.setScale(next);
    return this.scale;
  }

  // ms a frame takes to draw, waited for (render, then a one-pixel read that waits for the
  // drawing): the tests and the benchmark report it beside the frame rate
  frameMs(n = 5) {
    const gl = this.renderer.getContext(), px = new Uint8Array(4);
    const one = () => { this.render(); gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, px); };
    one();
    const t0 = performance.now();
    for (let i = 0; i < n; i++) one();
    return (performance.now() - t0) / n;
  }

  // the drawing buffer at `scale` of the canvas's CSS pixels, and never more than MAX_PIXELS
  // in all: software WebGL's time is the pixels it fills, so a large window starts at the
  // scale that keeps it under the budget instead of at full size and seconds of 3 fps
  setScale(scale) {
    const w = this.canvas.clientWidth || 640, h = this.canvas.clientHeight || 480;
    const cap = Math.sqrt(this.maxPixels / (w * h));
    this.scale = Math.max(0.2, Math.min(1, scale, cap));
    this.renderer.setPixelRatio(this.scale);
    this.renderer.setSize(w, h, false); // false: the canvas's CSS size stays 100 % of its box
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  resize() { this.setScale(this.scale); }

  // the drawing buffer (px) and the canvas's box (CSS px), for the page's tests
  sizes() {
    const c = this.canvas;
    return { buffer: [c.width, c.height], box: [c.clientWidth, c.clientHeight], scale: this.scale };
  }

  setRobot(hello) {
    const loader = new URDFLoader();
    // the URDF has primitives only (box, cylinder, sphere): no mesh to load, nothing fetched
    loader.loadMeshCb = (path, manager, done) => done(null, new Error(`no meshes: ${path}`));
    this.robot = loader.parse(hello.urdf);
    coarsen(this.robot);
    this.world.add(this.robot);
    this.jointNames = hello.urdf_joints;
    const n = hello.leg_names.length;
    const stanceMat = new THREE.MeshBasicMaterial({ color: 0x2e7d32 });
    const swingMat = new THREE.MeshBasicMaterial({ color: 0x9e9e9e });
    this.stanceMat = stanceMat; this.swingMat = swingMat;
    // at the contact, under the foot: larger than the foot's half, so it shows beside it
    const r = Math.max(0.008, hello.foot_radius * 0.7);
    for (let i = 0; i < n; i++) {
      const m = new THREE.Mesh(new THREE.SphereGeometry(r, 10, 6), stanceMat);
      this.world.add(m); this.markers.push(m);
      const ring = new THREE.Mesh(new THREE.RingGeometry(r * 1.4, r * 1.9, 24),
        new THREE.MeshBasicMaterial({ color: 0x6a1b9a, side: THREE.DoubleSide }));
      ring.position.set(...hello.stance.footholds[i]); ring.position.z = 0.0008;
      ring.visible = false;
      this.world.add(ring); this.footholds.push(ring);
      const lg = new THREE.BufferGeometry();
      lg.setAttribute('position', new THREE.BufferAttribute(new Float32Array(6), 3));
      const line = new THREE.Line(lg, new THREE.LineBasicMaterial({ color: 0x6a1b9a }));
      line.frustumCulled = false; line.visible = false;
      this.world.add(line); this.rollLines.push(line);
    }
  }

  // the simulated ground beyond the flat part (sim.ground): a ramp rising along +x from
  // ramp_start at `slope` rad, a step of step_height from step_start on, paving stones
  setGround(g) {
    if (!g) return;
    const mat = new THREE.MeshLambertMaterial({ color: 0xb7bdb0, side: THREE.DoubleSide });
    if (g.slope > 0) {
      const L = 10;
      const ramp = new THREE.Mesh(new THREE.PlaneGeometry(L, 20), mat);
      ramp.rotation.y = -g.slope; // +x rises
      ramp.position.set(g.ramp_start + (L / 2) * Math.cos(g.slope), 0, (L / 2) * Math.sin(g.slope) + 0.0003);
      this.world.add(ramp);
      // the ramp's own 0.1 m grid, lying on it: its slope reads against the flat ground's
      const grid = new THREE.GridHelper(4, 40, 0x8a8f86, 0x9ea399);
      grid.rotation.set(Math.PI / 2, -g.slope, 0, 'YXZ'); // onto x-y, then up along +x
      grid.position.set(g.ramp_start + 2 * Math.cos(g.slope), 0, 2 * Math.sin(g.slope) + 0.0008);
      this.world.add(grid);
    }
    if (g.step_height > 0) {
      const step = new THREE.Mesh(new THREE.BoxGeometry(10, 20, g.step_height), mat);
      step.position.set(g.step_start + 5, 0, g.step_height / 2);
      this.world.add(step);
    }
    // the paving stones, as the simulation drew them (the hello's heights, along x then y),
    // each a box from the ground up, a shade by its height so that the steps between read
    const heights = g.stone_heights || [];
    const size = g.stone_size, top = Math.max(g.stones_height || 0, 1e-9);
    for (let i = 0; i < heights.length; i++) {
      for (let j = 0; j < heights[i].length; j++) {
        const h = heights[i][j];
        if (!(h > 0)) continue;
        const shade = new THREE.Color(0x9ea399).lerp(new THREE.Color(0xd8d2c0), h / top);
        const stone = new THREE.Mesh(new THREE.BoxGeometry(size * 0.985, size * 0.985, h),
          new THREE.MeshLambertMaterial({ color: shade }));
        stone.position.set(g.stones_start + (i + 0.5) * size, -g.stones_half_width + (j + 0.5) * size, h / 2);
        this.world.add(stone);
      }
    }
  }

  // shown: {p, R (row-major 3x3), joints (flat, robot-file order)}
  setBody(shown) {
    if (!this.robot) return;
    const R = shown.R, p = shown.p;
    this._m.set(R[0], R[1], R[2], p[0], R[3], R[4], R[5], p[1], R[6], R[7], R[8], p[2], 0, 0, 0, 1);
    this.robot.position.set(p[0], p[1], p[2]);
    this.robot.quaternion.setFromRotationMatrix(this._m);
    for (let j = 0; j < this.jointNames.length; j++) this.robot.setJointValue(this.jointNames[j], shown.joints[j]);
    this.follow.set(p[0], p[1], p[2]);
    this.grid.position.x = Math.round(p[0]);
    this.grid.position.y = Math.round(p[1]);
  }

  setContacts(contacts, inStance) {
    for (let i = 0; i < this.markers.length && i < contacts.length; i++) {
      const c = contacts[i];
      this.markers[i].position.set(c[0], c[1], c[2]);
      this.markers[i].material = (!inStance || inStance[i]) ? this.stanceMat : this.swingMat;
    }
  }

  // on the ground under the feet (the server's serve/overlays.py: each vertex on the simulated
  // ground, the COG projected onto the support's plane), lifted 2 mm so the ground does not
  // hide them; a z missing (an older server, kinematics mode) is the flat ground
  setSupport(support, cog) {
    const a = this.polygon.geometry.attributes.position;
    const n = Math.min(support ? support.length : 0, 16);
    for (let i = 0; i < n; i++) a.setXYZ(i, support[i][0], support[i][1], (support[i][2] ?? 0) + 0.002);
    a.needsUpdate = true;
    this.polygon.geometry.setDrawRange(0, n);
    this.polygon.visible = n >= 3;
    if (cog) this.cog.position.set(cog[0], cog[1], (cog[2] ?? 0) + 0.0025);
  }

  // kinematics mode: the stance footholds and a line from each to where its contact rolled
  setRolled(footholds, contacts) {
    const on = !!footholds;
    for (let i = 0; i < this.footholds.length; i++) {
      this.footholds[i].visible = on;
      this.rollLines[i].visible = on;
      if (!on) continue;
      const a = this.rollLines[i].geometry.attributes.position;
      a.setXYZ(0, footholds[i][0], footholds[i][1], 0.001);
      a.setXYZ(1, contacts[i][0], contacts[i][1], 0.001);
      a.needsUpdate = true;
    }
  }

  // the camera is still gliding to the body
  moving() {
    if (!this.following) return false;
    const t = this.controls.target, f = this.follow;
    return Math.abs(t.x - f.x) + Math.abs(t.y - f.z) + Math.abs(t.z + f.y) > 1e-4;
  }

  render() {
    if (this.following) {
      // the camera's target glides to the body's centre (y up in three.js), the camera with it
      const t = this.controls.target;
      const goal = new THREE.Vector3(this.follow.x, this.follow.z, -this.follow.y);
      const d = goal.clone().sub(t).multiplyScalar(0.1);
      t.add(d); this.camera.position.add(d);
    }
    this.controls.update();
    this.renderer.render(this.scene, this.camera);
  }

  // where the body is drawn on the canvas, in 0..1 of its width and height (the tests: follow
  // keeps it centred)
  bodyOnScreen() {
    const v = new THREE.Vector3(this.follow.x, this.follow.z, -this.follow.y).project(this.camera);
    return [(v.x + 1) / 2, (1 - v.y) / 2];
  }
}
