// The robot in 3D: every frame placed where sipline computed it (data.placements, root frame,
// z up), the URDF's visual geometry on its link (urdf-loader; meshes embedded by sipline view),
// a stick figure along the link tree, the ground grid with the support polygon and the ZMP, and
// the paths of the frames the rows name (the swing foot).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { STLLoader } from 'three/examples/jsm/loaders/STLLoader.js';
import { OBJLoader } from 'three/examples/jsm/loaders/OBJLoader.js';
import { ColladaLoader } from 'three/examples/jsm/loaders/ColladaLoader.js';
import URDFLoader from 'urdf-loader';
import { sampleAt } from './util.js';

function decodeBase64(b64) {
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

// Placements as positions and quaternions per sample and frame.
function framesOverTime(data) {
  const nf = data.frames.length;
  const pos = [], quat = [];
  const m = new THREE.Matrix4();
  for (const p of data.placements) {
    const P = new Array(nf), Q = new Array(nf);
    for (let f = 0; f < nf; ++f) {
      const o = 12 * f;
      P[f] = new THREE.Vector3(p[o], p[o + 1], p[o + 2]);
      m.set(p[o + 3], p[o + 4], p[o + 5], 0, p[o + 6], p[o + 7], p[o + 8], 0, p[o + 9], p[o + 10], p[o + 11], 0, 0, 0, 0, 1);
      Q[f] = new THREE.Quaternion().setFromRotationMatrix(m);
    }
    pos.push(P);
    quat.push(Q);
  }
  return { pos, quat };
}

export function initScene(data, state, container) {
  const api = { onNote: null, ready: null, render: null };
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f6f9);
  renderer.domElement.id = 'scene-canvas';
  container.prepend(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
  camera.up.set(0, 0, 1);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f99, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);

  const { pos, quat } = framesOverTime(data);
  const nf = data.frames.length;
  // Bounding box of the motion: the camera and the grid fit it.
  const box = new THREE.Box3();
  for (const P of pos) for (const p of P) box.expandByPoint(p);
  // The ground: the support sole's plane z = 0 with a contact, else just below the motion (a
  // fixed-base arm may hang below its base).
  const groundZ = data.contacts.length ? 0 : box.min.z - 0.05 * Math.max(box.max.z - box.min.z, 0.1);
  box.expandByPoint(new THREE.Vector3(box.min.x, box.min.y, groundZ));
  const size = box.getSize(new THREE.Vector3());
  const center = box.getCenter(new THREE.Vector3());
  const extent = Math.max(size.x, size.y, size.z, 0.2);

  // Ground grid, 10 cm squares.
  const gridSize = Math.ceil(extent * 2 * 5) / 5;
  const grid = new THREE.GridHelper(gridSize, Math.round(gridSize / 0.1), 0x9aa3b0, 0xd5dae1);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(Math.round(center.x * 10) / 10, Math.round(center.y * 10) / 10, groundZ);
  scene.add(grid);
  scene.add(new THREE.AxesHelper(0.1));

  // Support polygon and ZMP, in the sole frame.
  let zmpMarker = null;
  const contact = data.contacts[0];
  let solePose = null;
  if (contact) {
    const p = contact.placement;
    solePose = new THREE.Matrix4().set(p[3], p[4], p[5], p[0], p[6], p[7], p[8], p[1], p[9], p[10], p[11], p[2], 0, 0, 0, 1);
    const [x0, x1, y0, y1] = contact.polygon;
    const shape = new THREE.Shape([new THREE.Vector2(x0, y0), new THREE.Vector2(x1, y0), new THREE.Vector2(x1, y1), new THREE.Vector2(x0, y1)]);
    const poly = new THREE.Mesh(new THREE.ShapeGeometry(shape),
      new THREE.MeshBasicMaterial({ color: 0x2e9e5b, transparent: true, opacity: 0.25, side: THREE.DoubleSide, depthWrite: false }));
    const outline = new THREE.LineLoop(new THREE.BufferGeometry().setFromPoints([
      new THREE.Vector3(x0, y0, 0), new THREE.Vector3(x1, y0, 0), new THREE.Vector3(x1, y1, 0), new THREE.Vector3(x0, y1, 0)]),
    new THREE.LineBasicMaterial({ color: 0x1d7a44 }));
    const zpath = new THREE.Line(new THREE.BufferGeometry().setFromPoints(contact.zmp_x.map((x, k) => new THREE.Vector3(x, contact.zmp_y[k], 0.001))),
      new THREE.LineBasicMaterial({ color: 0xc2410c }));
    zmpMarker = new THREE.Mesh(new THREE.CircleGeometry(0.008, 24), new THREE.MeshBasicMaterial({ color: 0xc2410c }));
    const g = new THREE.Group();
    g.add(poly, outline, zpath, zmpMarker);
    g.matrixAutoUpdate = false;
    g.matrix.copy(solePose);
    scene.add(g);
  }

  // One group per frame, placed from the data.
  const groups = data.frames.map((name) => {
    const g = new THREE.Group();
    g.name = name;
    scene.add(g);
    return g;
  });

  // Stick figure: a capsule along each edge of the link tree, a ball on each frame.
  const edges = data.robot.edges || [];
  const bone = new THREE.MeshStandardMaterial({ color: 0x4a6d8c, roughness: 0.55, metalness: 0.1 });
  const jointMat = new THREE.MeshStandardMaterial({ color: 0x24384d, roughness: 0.5 });
  const pathMat = new THREE.MeshStandardMaterial({ color: 0xc2410c, roughness: 0.4 });
  const pathFrames = new Set(data.path_frames || []);
  const radius = Math.max(0.006, extent * 0.012);
  const cyl = new THREE.CylinderGeometry(radius, radius, 1, 14);
  cyl.rotateX(Math.PI / 2);  // along z
  const bones = edges.map(() => {
    const m = new THREE.Mesh(cyl, bone);
    scene.add(m);
    return m;
  });
  const ball = new THREE.SphereGeometry(radius * 1.5, 16, 12);
  const balls = data.frames.map((_, f) => {
    const m = new THREE.Mesh(ball, pathFrames.has(f) ? pathMat : jointMat);
    scene.add(m);
    return m;
  });
  // The simulated robot (sipline simulate DIR; data.simulation), overlaid as an orange ghost of
  // the stick figure: every frame's origin as MuJoCo moved it.
  const sim = data.simulation ? data.simulation.positions.map((p) => data.frames.map((_, f) => new THREE.Vector3(p[3 * f], p[3 * f + 1], p[3 * f + 2]))) : null;
  const ghostMat = new THREE.MeshStandardMaterial({ color: 0xe8891c, roughness: 0.6, transparent: true, opacity: 0.6 });
  const ghostBones = sim ? edges.map(() => {
    const m = new THREE.Mesh(cyl, ghostMat);
    m.name = 'simulated';
    scene.add(m);
    return m;
  }) : [];
  const G = data.frames.map(() => new THREE.Vector3());
  // Paths of the frames the rows name.
  for (const f of pathFrames) {
    const pts = pos.map((P) => P[f]);
    const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts), new THREE.LineDashedMaterial({ color: 0xc2410c, dashSize: 0.02, gapSize: 0.01 }));
    line.computeLineDistances();
    scene.add(line);
  }

  // URDF geometry on its links (visual elements): primitives, and meshes sipline embedded.
  const meshes = data.robot.meshes || {};
  let pending = 0;
  let resolveReady;
  api.ready = new Promise((r) => (resolveReady = r));
  const note = (t) => api.onNote && api.onNote(t);
  let geometryCount = 0;
  if (data.robot.urdf) {
    const loader = new URDFLoader();
    loader.packages = (pkg) => `package://${pkg}`;
    loader.workingPath = '';
    loader.loadMeshCb = (path, manager, done) => {
      const b64 = meshes[path];
      if (b64 === undefined) {
        done(null);  // sipline view found no such file: its note says so, the stick figure stays
        return;
      }
      ++pending;
      try {
        const buf = decodeBase64(b64);
        if (/\.stl$/i.test(path)) {
          done(new THREE.Mesh(new STLLoader().parse(buf), new THREE.MeshStandardMaterial({ color: 0xb8c2cc })));
        } else if (/\.obj$/i.test(path)) {
          done(new OBJLoader().parse(new TextDecoder().decode(buf)));
        } else if (/\.dae$/i.test(path)) {
          done(new ColladaLoader().parse(new TextDecoder().decode(buf), '').scene);
        } else {
          note(`mesh ${path}: format not supported (STL, OBJ, DAE): drawn as the stick figure`);
          done(null);
        }
      } catch (e) {
        note(`mesh ${path} cannot be read (${e.message}): drawn as the stick figure`);
        done(null);
      } finally {
        --pending;
      }
    };
    try {
      const robot = loader.parse(data.robot.urdf);
      const index = new Map(data.frames.map((n, i) => [n, i]));
      for (const [name, link] of Object.entries(robot.links)) {
        const f = index.get(name);
        if (f === undefined) continue;
        for (const child of [...link.children]) {
          if (child.isURDFVisual) {
            groups[f].add(child);  // keeps the visual's origin relative to its link
            child.traverse((o) => {
              if (o.isMesh) ++geometryCount;
            });
          }
        }
      }
    } catch (e) {
      note(`the URDF cannot be drawn (${e.message}): stick figure only`);
    }
  }
  // Soles without geometry of their own get a flat plate the size of the support polygon (or
  // 20 x 10 cm), so that both feet read as feet.
  const plate = contact ? contact.polygon : [-0.1, 0.1, -0.05, 0.05];
  data.frames.forEach((name, f) => {
    if (!/sole|foot/i.test(name) || groups[f].children.length) return;
    const m = new THREE.Mesh(new THREE.BoxGeometry(plate[1] - plate[0], plate[3] - plate[2], 0.012),
      new THREE.MeshStandardMaterial({ color: 0x6f8ba6, roughness: 0.6, transparent: true, opacity: 0.85 }));
    m.position.set((plate[0] + plate[1]) / 2, (plate[2] + plate[3]) / 2, 0.006);
    groups[f].add(m);
  });

  // With geometry, the stick figure is a thin skeleton inside it.
  if (geometryCount > 0) {
    bone.transparent = true;
    bone.opacity = 0.55;
  }

  // Camera: look at the motion from its right side (the sagittal plane), a little above.
  const dist = extent * 1.8;
  camera.position.set(center.x + dist * 0.5, center.y - dist * 1.0, center.z + dist * 0.18);
  const controls = new OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.update();

  let dirty = true;
  const render = () => {
    renderer.render(scene, camera);
    dirty = false;
  };
  api.render = render;
  controls.addEventListener('change', () => (dirty = true));

  const tmp = new THREE.Vector3();
  const P = data.frames.map(() => new THREE.Vector3());
  // Each bone along its edge between the frames' origins X.
  const placeBones = (list, X) => edges.forEach(([p, c], i) => {
    const m = list[i];
    tmp.subVectors(X[c], X[p]);
    const len = tmp.length();
    m.visible = len > 1e-6;
    if (!m.visible) return;
    m.position.addVectors(X[p], X[c]).multiplyScalar(0.5);
    m.scale.set(1, 1, len);
    m.lookAt(X[c]);
  });
  const place = (t) => {
    const [k, a] = sampleAt(data, t);
    for (let f = 0; f < nf; ++f) {
      P[f].copy(pos[k][f]).lerp(pos[k + 1][f], a);
      groups[f].position.copy(P[f]);
      groups[f].quaternion.copy(quat[k][f]).slerp(quat[k + 1][f], a);
      balls[f].position.copy(P[f]);
    }
    placeBones(bones, P);
    if (sim) {
      for (let f = 0; f < nf; ++f) G[f].copy(sim[k][f]).lerp(sim[k + 1][f], a);
      placeBones(ghostBones, G);
    }
    if (zmpMarker) {
      zmpMarker.position.set(contact.zmp_x[k] * (1 - a) + contact.zmp_x[k + 1] * a, contact.zmp_y[k] * (1 - a) + contact.zmp_y[k + 1] * a, 0.002);
    }
    dirty = true;
  };
  state.onTime.push(place);

  const resize = () => {
    const w = container.clientWidth, h = container.clientHeight;
    renderer.setSize(w, h, false);
    renderer.domElement.style.width = `${w}px`;
    renderer.domElement.style.height = `${h}px`;
    camera.aspect = w / Math.max(h, 1);
    camera.updateProjectionMatrix();
    dirty = true;
  };
  new ResizeObserver(resize).observe(container);
  resize();
  const loop = () => {
    if (dirty) render();
    requestAnimationFrame(loop);
  };
  requestAnimationFrame(loop);
  // Ready once every mesh callback has run (they are synchronous here: the data is embedded).
  const check = () => (pending === 0 ? resolveReady(true) : setTimeout(check, 20));
  check();
  return api;
}
