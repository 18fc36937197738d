// srsplan report viewer: replays every solver's joint trajectory on the robot's visual meshes.
// Reads the JSON block <script id="srsplan-data"> written by app/report.cpp (format 1): float32 and
// uint32 arrays are base64 of little-endian values. Poses the meshes by forward kinematics of the
// exported chain: T_i = T_{i-1} * X_PJ_i * Rot(axis_i, q_i), visual pose = T_body * X_BS.
// Reports through attributes of the body element: data-srsplan-status = ready (with data-meshes,
// data-frames, data-solvers, data-obstacles, data-sim-parts, data-frame,
// data-sim-depth-m: the bolt depth drawn; data-fk-probe with `#probe=`) or "error: " and the message.
(function () {
  'use strict';

  var body = document.body;
  function fail(message) {
    window.srsplanFailed = true;
    body.setAttribute('data-srsplan-status', 'error: ' + message);
    var readout = document.getElementById('readout');
    if (readout) readout.textContent = 'Replay unavailable: ' + message;
  }
  window.addEventListener('error', function (e) { fail(e.message || String(e)); });
  window.addEventListener('unhandledrejection', function (e) { fail(String(e.reason)); });

  function bytes(b64) {
    var s = atob(b64), out = new Uint8Array(s.length);
    for (var i = 0; i < s.length; ++i) out[i] = s.charCodeAt(i);
    return out;
  }
  function f32(b64) { return new Float32Array(bytes(b64).buffer); }
  function u32(b64) { return new Uint32Array(bytes(b64).buffer); }
  function matrixOf(pose) {  // [x, y, z, qx, qy, qz, qw]
    var m = new THREE.Matrix4();
    m.compose(new THREE.Vector3(pose[0], pose[1], pose[2]),
              new THREE.Quaternion(pose[3], pose[4], pose[5], pose[6]), new THREE.Vector3(1, 1, 1));
    return m;
  }
  function hashParams() {
    var out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      var i = kv.indexOf('=');
      if (i > 0) out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1));
    });
    return out;
  }

  // Solver colours: no red or orange, which mean clearance and the robot's paint.
  var kPalette = [0x1f77b4, 0x2ca02c, 0x9467bd, 0x17becf, 0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22];
  var kLinkColours = [0x9a9a9a, 0xf07d00];   // base and flange grey, the moving links KUKA orange
  var kNear = new THREE.Color(0xff2020), kContact = new THREE.Color(0x7a0000);

  function main() {
    if (window.srsplanFailed) return;
    if (typeof THREE === 'undefined') throw new Error('three.js did not load');
    var data = JSON.parse(document.getElementById('srsplan-data').textContent);
    if (data.format !== 1) throw new Error('unknown data format ' + data.format);
    var frames = data.frames, robot = data.robot, n = robot.chain.length;

    var viewport = document.getElementById('viewport');
    var renderer = new THREE.WebGLRenderer({ antialias: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xf4f6f8);
    viewport.appendChild(renderer.domElement);
    var scene = new THREE.Scene();
    var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 100);
    camera.up.set(0, 0, 1);  // the robot's base frame is z-up
    scene.add(new THREE.HemisphereLight(0xffffff, 0x606070, 0.75));
    var sun = new THREE.DirectionalLight(0xffffff, 0.7);
    sun.position.set(2, -3, 4);
    scene.add(sun);
    var grid = new THREE.GridHelper(2, 20, 0xb0b0b0, 0xd8d8d8);
    grid.rotation.x = Math.PI / 2;
    scene.add(grid);
    scene.add(new THREE.AxesHelper(0.2));

    // Geometries of the meshes, shared by every robot.
    var geometries = robot.meshes.map(function (m) {
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(f32(m.positions_f32), 3));
      g.setIndex(new THREE.BufferAttribute(u32(m.indices_u32), 1));
      if (g.attributes.position.count !== m.vertices || g.index.count !== 3 * m.triangles) {
        throw new Error('mesh ' + m.file + ': buffer sizes do not match its counts');
      }
      g.computeVertexNormals();
      return g;
    });
    function visualGeometry(v) {
      var d = v.dimensions_m;
      if (v.type === 'mesh') return geometries[v.mesh];
      if (v.type === 'box') return new THREE.BoxBufferGeometry(d[0], d[1], d[2]);
      if (v.type === 'sphere') return new THREE.SphereBufferGeometry(d[0], 24, 16);
      var c = new THREE.CylinderBufferGeometry(d[0], d[0], d[1], 32);  // URDF cylinders lie along z
      c.rotateX(Math.PI / 2);
      return c;
    }
    var visualOffsets = robot.visuals.map(function (v) { return matrixOf(v.X_BS); });
    var jointOffsets = robot.chain.map(function (j) { return matrixOf(j.X_PJ); });
    var jointAxes = robot.chain.map(function (j) { return new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]); });

    var meshCount = 0;
    function makeRobot(solver, index) {
      var group = new THREE.Group();
      var parts = robot.visuals.map(function (v) {
        var base = new THREE.Color(kLinkColours[v.body === 0 || v.body >= n ? 0 : 1]);
        var material = new THREE.MeshStandardMaterial({ color: base, metalness: 0.1, roughness: 0.6 });
        var mesh = new THREE.Mesh(visualGeometry(v), material);
        mesh.matrixAutoUpdate = false;
        group.add(mesh);
        ++meshCount;
        var link = solver.clearance_links ? solver.clearance_links.indexOf(v.link) : -1;
        return { mesh: mesh, base: base, body: v.body, clearanceIndex: link };
      });
      scene.add(group);
      var colour = kPalette[index % kPalette.length];
      var trail = new THREE.BufferGeometry();
      var elbow = f32(solver.elbow_f32);
      trail.setAttribute('position', new THREE.BufferAttribute(elbow, 3));
      var trailLine = new THREE.Line(trail, new THREE.LineBasicMaterial({ color: colour, transparent: true, depthTest: false }));
      trailLine.userData.frame = true;
      scene.add(trailLine);
      var marker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.015, 16, 12),
                                  new THREE.MeshBasicMaterial({ color: colour, depthTest: false }));
      marker.renderOrder = 2;
      trailLine.renderOrder = 1;
      scene.add(marker);
      return {
        solver: solver, group: group, parts: parts, trail: trailLine, marker: marker, elbow: elbow,
        q: f32(solver.q_f32), status: f32(solver.status_f32), colour: colour,
        links: solver.clearance_links || [],
        clearance: solver.link_clearance_f32 ? f32(solver.link_clearance_f32) : null,
        minClearance: solver.min_clearance_f32 ? f32(solver.min_clearance_f32) : null,
        collision: solver.collision_f32 ? f32(solver.collision_f32) : null
      };
    }
    var robots = data.solvers.map(makeRobot);
    robots.forEach(function (r) {
      if (r.q.length !== frames * n) throw new Error(r.solver.label + ': ' + r.q.length + ' joint values, expected ' + frames * n);
    });

    // The tool path (the targets) and a marker at the current target.
    var toolPath = f32(data.tool_path_f32);
    var pathGeometry = new THREE.BufferGeometry();
    pathGeometry.setAttribute('position', new THREE.BufferAttribute(toolPath, 3));
    var pathLine = new THREE.Line(pathGeometry, new THREE.LineBasicMaterial({ color: 0x404040 }));
    pathLine.userData.frame = true;
    scene.add(pathLine);
    var toolMarker = new THREE.Mesh(new THREE.SphereBufferGeometry(0.008, 12, 8),
                                    new THREE.MeshBasicMaterial({ color: 0x202020 }));
    scene.add(toolMarker);

    // Obstacles, in the base frame.
    var obstacleCount = 0, notes = [];
    var obstacleMaterial = new THREE.MeshStandardMaterial({ color: 0x7f9cc0, transparent: true, opacity: 0.5,
                                                            roughness: 0.8, side: THREE.DoubleSide });
    var planeMaterial = new THREE.MeshStandardMaterial({ color: 0x8090a0, transparent: true, opacity: 0.25,
                                                         side: THREE.DoubleSide, depthWrite: false });
    ((data.scene && data.scene.obstacles) || []).forEach(function (o) {
      var object;
      var r = o.radius_m, len = o.length_m;
      if (o.shape === 'box') {
        object = new THREE.Mesh(new THREE.BoxBufferGeometry(o.size_m[0], o.size_m[1], o.size_m[2]), obstacleMaterial);
      } else if (o.shape === 'sphere') {
        object = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 32, 20), obstacleMaterial);
      } else if (o.shape === 'cylinder' || o.shape === 'capsule') {
        object = new THREE.Group();
        var cyl = new THREE.CylinderBufferGeometry(r, r, len, 40);
        cyl.rotateX(Math.PI / 2);
        object.add(new THREE.Mesh(cyl, obstacleMaterial));
        if (o.shape === 'capsule') {
          [-0.5 * len, 0.5 * len].forEach(function (z) {
            var cap = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 32, 16), obstacleMaterial);
            cap.position.z = z;
            object.add(cap);
          });
        }
      } else if (o.shape === 'plane') {
        object = new THREE.Mesh(new THREE.PlaneBufferGeometry(2, 2), planeMaterial);  // solid below its z = 0
      } else if (o.shape === 'mesh' && o.mesh) {
        var g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(f32(o.mesh.positions_f32), 3));
        g.setIndex(new THREE.BufferAttribute(u32(o.mesh.indices_u32), 1));
        g.computeVertexNormals();
        object = new THREE.Mesh(g, obstacleMaterial);
      } else {
        notes.push('obstacle ' + o.name + ' (' + o.shape + ') not drawn' + (o.mesh_error ? ': ' + o.mesh_error : ''));
        return;
      }
      object.position.set(o.position_m[0], o.position_m[1], o.position_m[2]);
      var q = o.quaternion_wxyz;
      object.quaternion.set(q[1], q[2], q[3], q[0]);
      object.userData.frame = o.shape !== 'plane';
      scene.add(object);
      ++obstacleCount;
    });

    // The simulated parts (data.simulation, when the run was simulated): the plate at the hole frame,
    // the bolt slid by -depth along and turned by -2 pi depth / pitch about the hole's z (a right-hand
    // thread), the gripper on the robot's tool frame with its fingers at the sample's finger position;
    // the sample is the shown solver's last one up to the time its reference reached the replay frame
    // (frame_time_f32).
    var simParts = [], simCount = 0;
    if (data.simulation) {
      var partMaterial = new THREE.MeshStandardMaterial({ color: 0xb8bcc4, metalness: 0.6, roughness: 0.35 });
      var plateMaterial = new THREE.MeshStandardMaterial({ color: 0x6f7f8f, metalness: 0.3, roughness: 0.6 });
      var gripperMaterial = new THREE.MeshStandardMaterial({ color: 0x303338, metalness: 0.2, roughness: 0.7 });
      data.simulation.parts.forEach(function (p) {
        var g = new THREE.BufferGeometry();
        g.setAttribute('position', new THREE.BufferAttribute(f32(p.mesh.positions_f32), 3));
        g.setIndex(new THREE.BufferAttribute(u32(p.mesh.indices_u32), 1));
        if (g.attributes.position.count !== p.mesh.vertices || g.index.count !== 3 * p.mesh.triangles) {
          throw new Error('simulated part ' + p.link + ': buffer sizes do not match its counts');
        }
        g.computeVertexNormals();
        var material = p.attach === 'tool' ? gripperMaterial : p.chain.length ? partMaterial : plateMaterial;
        var mesh = new THREE.Mesh(g, material);
        mesh.matrixAutoUpdate = false;
        scene.add(mesh);  // small and at the tool path: not part of the view's box
        ++simCount;
        simParts.push({ mesh: mesh, X_LV: matrixOf(p.X_LV), tool: p.attach === 'tool', chain: p.chain.map(function (j) {
          return { kind: j.kind, multiplier: j.multiplier, X_PL: matrixOf(j.X_PL),
                   axis: new THREE.Vector3(j.axis[0], j.axis[1], j.axis[2]) };
        }) });
      });
    }
    var simData = data.solvers.map(function (s) {
      if (!s.simulation) return null;
      var sim = { time: f32(s.simulation.time_f32), depth: f32(s.simulation.depth_f32),
                  finger: f32(s.simulation.finger_f32),
                  frameTime: f32(s.simulation.frame_time_f32), hole: matrixOf(s.simulation.hole_frame),
                  pitch: s.simulation.pitch_m, status: s.simulation.status };
      if (sim.time.length !== s.simulation.samples || sim.depth.length !== s.simulation.samples ||
          sim.finger.length !== s.simulation.samples ||
          sim.frameTime.length !== frames) {
        throw new Error(s.label + ': simulation arrays do not match their counts');
      }
      return sim;
    });
    var simMatrix = new THREE.Matrix4(), simJoint = new THREE.Matrix4();
    function simSample(sim, f) {  // index of the last sample at or before frame f's time (-1: none yet)
      var t = sim.frameTime[f], lo = -1, hi = sim.time.length - 1;
      while (lo < hi) {
        var mid = (lo + hi + 1) >> 1;
        if (sim.time[mid] <= t) lo = mid; else hi = mid - 1;
      }
      return lo;
    }
    // The gripper's root: the shown robot's tool frame, T[n] X_NT (pose() has just run its FK).
    var toolOffset = matrixOf(robot.X_NT);
    function poseSimulation(index, f) {  // returns a readout text
      var sim = index >= 0 ? simData[index] : null;
      simParts.forEach(function (p) { p.mesh.visible = !!sim; });
      if (!sim) { body.removeAttribute('data-sim-depth-m'); return ''; }
      var k = simSample(sim, f), depth = k >= 0 ? sim.depth[k] : 0, finger = k >= 0 ? sim.finger[k] : 0;
      body.setAttribute('data-sim-depth-m', depth.toExponential(6));
      forwardKinematics(robots[index], f);
      simParts.forEach(function (p) {
        if (p.tool) simMatrix.multiplyMatrices(T[n], toolOffset); else simMatrix.copy(sim.hole);
        p.chain.forEach(function (j) {
          simMatrix.multiply(j.X_PL);
          var v = p.tool ? finger * j.multiplier : j.kind === 'prismatic' ? -depth : -2 * Math.PI * depth / sim.pitch;
          if (j.kind === 'prismatic') {
            simMatrix.multiply(simJoint.makeTranslation(v * j.axis.x, v * j.axis.y, v * j.axis.z));
          } else if (j.kind === 'revolute') {
            simMatrix.multiply(simJoint.makeRotationAxis(j.axis, v));
          }
        });
        p.mesh.matrix.multiplyMatrices(simMatrix, p.X_LV);
        p.mesh.matrixWorldNeedsUpdate = true;
      });
      return 'simulation t ' + sim.frameTime[f].toFixed(2) + ' s, bolt depth ' + (1000 * depth).toFixed(3) + ' mm';
    }

    // Forward kinematics of frame f for one robot: T[i] = pose of body i in the base frame.
    var T = [], rot = new THREE.Matrix4(), tmp = new THREE.Matrix4();
    for (var b = 0; b <= n; ++b) T.push(new THREE.Matrix4());
    var margin = data.colour_margin_m;
    function forwardKinematics(r, f) {
      T[0].identity();
      for (var i = 0; i < n; ++i) {
        rot.makeRotationAxis(jointAxes[i], r.q[f * n + i]);
        T[i + 1].multiplyMatrices(T[i], jointOffsets[i]).multiply(rot);
      }
    }
    // Check of this FK against the run's: the elbow point of trajectory_<label>.csv is the origin of
    // joint 4's frame (planner/path_metrics.h), i.e. of body 4 here. Largest gap over every frame (m).
    var fkError = 0, origin = new THREE.Vector3();
    if (n >= 4) {
      robots.forEach(function (r) {
        for (var f = 0; f < frames; ++f) {
          forwardKinematics(r, f);
          origin.setFromMatrixPosition(T[4]);
          var gap = Math.hypot(origin.x - r.elbow[3 * f], origin.y - r.elbow[3 * f + 1],
                               origin.z - r.elbow[3 * f + 2]);
          if (isFinite(gap)) fkError = Math.max(fkError, gap);
        }
      });
    }
    function pose(r, f) {
      forwardKinematics(r, f);
      var L = r.links.length;
      r.parts.forEach(function (p, k) {
        tmp.multiplyMatrices(T[Math.min(p.body, n)], visualOffsets[k]);
        p.mesh.matrix.copy(tmp);
        p.mesh.matrixWorldNeedsUpdate = true;
        var colour = p.base;
        if (r.clearance && p.clearanceIndex >= 0) {
          var d = r.clearance[f * L + p.clearanceIndex];
          if (d <= 0) colour = kContact; else if (d < margin) colour = kNear;
        }
        p.mesh.material.color.copy(colour);
      });
      r.marker.position.set(r.elbow[3 * f], r.elbow[3 * f + 1], r.elbow[3 * f + 2]);
    }

    // Controls.
    var params = hashParams();
    var solverSelect = document.getElementById('solver'), compareSelect = document.getElementById('compare');
    robots.forEach(function (r) {
      [solverSelect, compareSelect].forEach(function (s) {
        var opt = document.createElement('option');
        opt.value = r.solver.label;
        var name = r.solver.solver_name;
        opt.textContent = r.solver.label + (name !== r.solver.label ? ' (' + name + ')' : '');
        opt.style.color = '#' + ('000000' + r.colour.toString(16)).slice(-6);
        s.appendChild(opt);
      });
    });
    function byLabel(label) {
      for (var i = 0; i < robots.length; ++i) if (robots[i].solver.label === label) return robots[i];
      return null;
    }
    if (params.solver && !byLabel(params.solver)) throw new Error('#solver=' + params.solver + ': no such solver');
    solverSelect.value = params.solver || (byLabel('srs') || robots[0]).solver.label;  // the paper's IK first
    compareSelect.value = params.compare && byLabel(params.compare) ? params.compare : '';
    var marginInput = document.getElementById('margin');
    marginInput.value = Math.round(margin * 1000);
    marginInput.addEventListener('input', function () {
      var v = parseFloat(marginInput.value);
      if (isFinite(v) && v >= 0) { margin = v / 1000; show(); }
    });
    var slider = document.getElementById('slider');
    slider.max = frames - 1;
    var frame = 0, playing = true, speed = 1, kFramesPerSecond = 30;
    if (params.frame !== undefined) {
      frame = Math.max(0, Math.min(frames - 1, parseInt(params.frame, 10) || 0));
      playing = false;
    }
    var playButton = document.getElementById('play');
    function setPlaying(p) { playing = p; playButton.textContent = p ? 'Pause' : 'Play'; }
    setPlaying(playing);
    playButton.addEventListener('click', function () {
      if (!playing && frame >= frames - 1) frame = 0;
      setPlaying(!playing);
    });
    slider.addEventListener('input', function () { frame = parseInt(slider.value, 10); setPlaying(false); show(); });
    document.getElementById('speed').addEventListener('change', function (e) { speed = parseFloat(e.target.value); });
    // Space: play / pause; arrow keys: one frame back or on (not while typing in a field).
    document.addEventListener('keydown', function (e) {
      var t = e.target.tagName;
      if (t === 'INPUT' || t === 'SELECT' || t === 'TEXTAREA') return;
      if (e.key === ' ') { playButton.click(); e.preventDefault(); }
      if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
        frame = Math.max(0, Math.min(frames - 1, frame + (e.key === 'ArrowLeft' ? -1 : 1)));
        setPlaying(false);
        show();
        e.preventDefault();
      }
    });
    solverSelect.addEventListener('change', show);
    compareSelect.addEventListener('change', show);

    var readout = document.getElementById('readout');
    function show() {
      var shown = byLabel(solverSelect.value), other = byLabel(compareSelect.value);
      if (other === shown) other = null;
      robots.forEach(function (r) {
        var visible = r === shown || r === other;
        r.group.visible = visible;
        r.marker.visible = visible;
        r.trail.material.opacity = visible ? 1 : 0.25;
        r.parts.forEach(function (p) {
          if (p.mesh.material.transparent !== (r === other)) {
            p.mesh.material.transparent = r === other;
            p.mesh.material.needsUpdate = true;
          }
          p.mesh.material.opacity = r === other ? 0.35 : 1;
        });
        if (visible) pose(r, frame);
      });
      toolMarker.position.set(toolPath[3 * frame], toolPath[3 * frame + 1], toolPath[3 * frame + 2]);
      slider.value = frame;
      var cycle = data.points_per_cycle > 0 ? Math.floor(frame / data.points_per_cycle) : 0;
      document.getElementById('frame-label').textContent = 'frame ' + frame + ' / ' + (frames - 1) +
          (data.closed ? ', cycle ' + cycle : '');
      var lines = [shown, other].filter(Boolean).map(function (r) {
        var s = r.solver.label + ': ' + r.solver.status_names[r.status[frame]];
        if (r.minClearance) {
          s += ', clearance ' + (1000 * r.minClearance[frame]).toFixed(1) + ' mm' + (r.collision[frame] ? ' (collision)' : '');
        }
        return s;
      });
      var simText = poseSimulation(robots.indexOf(shown), frame);
      if (simText) lines.push(simText);
      readout.textContent = lines.concat(notes).join(' | ');
      body.setAttribute('data-frame', String(frame));
    }

    // The view: the robot, the lines and the obstacles but planes, framed from the front right, above.
    var box = new THREE.Box3();
    pose(robots[0], frame);
    robots[0].group.updateMatrixWorld(true);
    box.expandByObject(robots[0].group);
    scene.children.forEach(function (c) {
      if (c.userData.frame) box.expandByObject(c);
    });
    var centre = box.getCenter(new THREE.Vector3()), size = Math.max(0.3, box.getSize(new THREE.Vector3()).length());
    var controls = new THREE.OrbitControls(camera, renderer.domElement);
    function resetView() {
      camera.position.set(centre.x + 0.75 * size, centre.y - 0.95 * size, centre.z + 0.45 * size);
      controls.target.copy(centre);
      controls.update();
    }
    document.getElementById('reset').addEventListener('click', resetView);
    resetView();

    function resize() {
      var w = Math.max(320, viewport.clientWidth), h = Math.max(240, viewport.clientHeight);
      renderer.setSize(w, h);
      camera.aspect = w / h;
      camera.updateProjectionMatrix();
    }
    window.addEventListener('resize', resize);
    resize();

    // For tests, the URL's `probe=F1,F2,...`: at each of those frames every solver's drawn pose, read
    // back from its meshes: the tool frame (the last body's mesh through the inverse of its visual
    // offset, times X_NT) and the elbow (body 4's frame origin), on the body as data-fk-probe =
    // "label frame x y z qx qy qz qw ex ey ez" entries joined by ';' (metres, a unit quaternion).
    if (params.probe !== undefined) {
      var bodyFrame = function (r, body) {
        for (var k = 0; k < r.parts.length; ++k) {
          if (r.parts[k].body === body) {
            return new THREE.Matrix4().multiplyMatrices(r.parts[k].mesh.matrix,
                                                        new THREE.Matrix4().getInverse(visualOffsets[k]));
          }
        }
        throw new Error('probe: body ' + body + ' has no visual');
      };
      var entries = [];
      params.probe.split(',').forEach(function (text) {
        var f = parseInt(text, 10);
        if (!(f >= 0 && f < frames) || String(f) !== text) throw new Error('#probe=' + params.probe + ': bad frame ' + text);
        robots.forEach(function (r) {
          pose(r, f);
          var tool = bodyFrame(r, n).multiply(toolOffset);
          var p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
          tool.decompose(p, q, s);
          var e = new THREE.Vector3().setFromMatrixPosition(bodyFrame(r, 4));
          entries.push([r.solver.label, f].concat([p.x, p.y, p.z, q.x, q.y, q.z, q.w, e.x, e.y, e.z].map(function (v) {
            return v.toPrecision(12);
          })).join(' '));
        });
      });
      body.setAttribute('data-fk-probe', entries.join(';'));
    }
    show();
    renderer.render(scene, camera);
    if (!window.srsplanFailed) {
      body.setAttribute('data-meshes', String(meshCount));
      body.setAttribute('data-frames', String(frames));
      body.setAttribute('data-solvers', String(robots.length));
      body.setAttribute('data-obstacles', String(obstacleCount));
      body.setAttribute('data-sim-parts', String(simCount));
      body.setAttribute('data-fk-error-m', fkError.toExponential(3));
      body.setAttribute('data-srsplan-status', 'ready');
    }

    var last = null, carry = 0;
    function tick(t) {
      if (playing && last !== null) {
        carry += (t - last) / 1000 * kFramesPerSecond * speed;
        var step = Math.floor(carry);
        if (step > 0) {
          carry -= step;
          frame += step;
          if (frame >= frames - 1) { frame = frames - 1; setPlaying(false); }
          show();
        }
      }
      last = t;
      renderer.render(scene, camera);
      requestAnimationFrame(tick);
    }
    requestAnimationFrame(tick);
  }

  try {
    main();
  } catch (e) {
    fail(e && e.message ? e.message : String(e));
  }
})();
