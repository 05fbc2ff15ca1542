// gaitopt walk viewer: plays back the poses of replay trajectories (window.GAITOPT_WALK, written
// by results/walk_page.cpp from trajectory.csv) with three.js. Nothing is simulated here: each
// frame shows the recorded pose of the 16 parts at or before the displayed time.
(function () {
  'use strict';
  var data = window.GAITOPT_WALK;
  var root = document.getElementById('gaitopt-viewer');
  var COLORS = [0xe8702a, 0x2a7be8, 0x2aa84a, 0x9b3ad6, 0xc9a227, 0x555555];
  var PART_STRIDE = 7;  // x, y, z, qw, qx, qy, qz per part, as trajectory.csv
  var SIDE_GAP = 0.6;   // m between gaits shown side by side

  root.classList.add('gv-root');
  root.innerHTML =
      '<div class="gv-canvas"></div><div class="gv-legend"></div><div class="gv-clock"></div>' +
      '<div class="gv-bar"><div class="gv-row">' +
      '<button id="gv-play" type="button">Play</button>' +
      '<input id="gv-time" type="range" min="0" step="0.001" value="0">' +
      '<span id="gv-status" class="gv-status"></span>' +
      '<label>speed <select id="gv-speed"><option value="0.25">1/4x</option>' +
      '<option value="0.5">1/2x</option><option value="1" selected>1x</option>' +
      '<option value="2">2x</option><option value="4">4x</option></select></label>' +
      '<label><input id="gv-follow" type="checkbox" checked> follow</label>' +
      '</div><div class="gv-ticks"></div></div>';
  var holder = root.querySelector('.gv-canvas');
  var playButton = root.querySelector('#gv-play');
  var slider = root.querySelector('#gv-time');
  var statusText = root.querySelector('#gv-status');
  var speedSelect = root.querySelector('#gv-speed');
  var followBox = root.querySelector('#gv-follow');
  var clock = root.querySelector('.gv-clock');

  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  holder.appendChild(renderer.domElement);
  var scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe6ec);
  var camera = new THREE.PerspectiveCamera(40, 1, 0.01, 50);
  camera.up.set(0, 0, 1);  // the simulation's z is up
  scene.add(new THREE.AmbientLight(0xffffff, 0.55));
  var sun = new THREE.DirectionalLight(0xffffff, 0.7);
  sun.position.set(1, -2, 3);
  scene.add(sun);

  // Floor with a 5 cm grid (lines every 0.05 m, bold every 0.25 m) in the x-y plane.
  var floor = new THREE.Mesh(new THREE.PlaneGeometry(20, 20),
                             new THREE.MeshLambertMaterial({color: 0xc8c8c0}));
  scene.add(floor);
  var grid = new THREE.GridHelper(4, 80, 0x8a8a80, 0xa8a8a0);
  grid.rotation.x = Math.PI / 2;
  grid.position.z = 0.0005;
  scene.add(grid);
  var bold = new THREE.GridHelper(4, 16, 0x606058, 0x707068);
  bold.rotation.x = Math.PI / 2;
  bold.position.z = 0.0008;
  scene.add(bold);

  function partGeometry(part) {
    var s = part.size;
    if (part.shape === 'box') return new THREE.BoxGeometry(s[0], s[1], s[2]);
    if (part.shape === 'sphere') return new THREE.SphereGeometry(s[0], 16, 12);
    if (part.shape === 'cylinder') {
      var c = new THREE.CylinderGeometry(s[0], s[0], s[1], 24);
      c.rotateX(Math.PI / 2);  // three.js cylinders stand on y; ODE's on z
      return c;
    }
    // triangle: equilateral plate, circumradius s[0], thickness s[1], vertices at the legs'
    // headings (-120, 0, 120 degrees) in the part's frame.
    var shape = new THREE.Shape();
    for (var k = 0; k < 3; ++k) {
      var a = (k - 1) * 2 * Math.PI / 3;
      if (k === 0) shape.moveTo(s[0] * Math.cos(a), s[0] * Math.sin(a));
      else shape.lineTo(s[0] * Math.cos(a), s[0] * Math.sin(a));
    }
    var g = new THREE.ExtrudeGeometry(shape, {depth: s[1], bevelEnabled: false});
    g.translate(0, 0, -s[1] / 2);
    return g;
  }

  var duration = 0;
  var gaits = data.gaits.map(function (gait, k) {
    var ghost = data.layout === 'ghost' && k > 0;
    var color = COLORS[k % COLORS.length];
    var group = new THREE.Group();
    group.position.y = data.layout === 'ghost' ? 0 : -k * SIDE_GAP;
    scene.add(group);
    var material = new THREE.MeshLambertMaterial(
        {color: color, transparent: ghost, opacity: ghost ? 0.35 : 1, depthWrite: !ghost});
    var touching = new THREE.MeshLambertMaterial(
        {color: 0xd01818, transparent: ghost, opacity: ghost ? 0.35 : 1});
    var meshes = gait.parts.map(function (part) {
      var mesh = new THREE.Mesh(partGeometry(part), material);
      mesh.userData.leg = part.leg;
      group.add(mesh);
      return mesh;
    });
    // The torso's path as a trail, and a footprint on the floor for every frame a foot touches.
    var n = gait.t.length;
    var trail = new Float32Array(3 * n);
    var prints = [];
    for (var leg = 0; leg < 3; ++leg) prints.push([]);
    var printCount = [];
    for (var f = 0; f < n; ++f) {
      var p = gait.pose[f];
      trail[3 * f] = p[0]; trail[3 * f + 1] = p[1]; trail[3 * f + 2] = p[2];
      var counts = [];
      for (var l = 0; l < 3; ++l) {
        if (gait.contact[f][l]) {
          var b = gait.foot_parts[l] * PART_STRIDE;
          prints[l].push(p[b], p[b + 1], 0.001);
        }
        counts.push(prints[l].length / 3);
      }
      printCount.push(counts);
    }
    var trailGeometry = new THREE.BufferGeometry();
    trailGeometry.setAttribute('position', new THREE.BufferAttribute(trail, 3));
    var trailLine = new THREE.Line(trailGeometry, new THREE.LineBasicMaterial({color: color}));
    group.add(trailLine);
    var printGeometries = prints.map(function (list) {
      var g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(list), 3));
      group.add(new THREE.Points(g, new THREE.PointsMaterial({color: 0x303030, size: 0.006})));
      return g;
    });
    duration = Math.max(duration, gait.t[n - 1]);
    return {data: gait, group: group, meshes: meshes, material: material, touching: touching,
            trail: trailGeometry, prints: printGeometries, printCount: printCount, frame: -1};
  });

  // Legend: colour, label, fitness.
  root.querySelector('.gv-legend').innerHTML = gaits.map(function (g, k) {
    var c = '#' + ('000000' + COLORS[k % COLORS.length].toString(16)).slice(-6);
    var fit = typeof g.data.fitness === 'number' ? ', fitness ' + g.data.fitness.toFixed(3) : '';
    return '<div><i style="background:' + c + '"></i>' + escapeHtml(g.data.label) + fit +
           (data.layout === 'ghost' && k > 0 ? ' (ghost)' : '') + '</div>';
  }).join('');
  function escapeHtml(s) {
    return String(s).replace(/[&<>"]/g, function (c) {
      return {'&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;'}[c];
    });
  }

  // The time line: the boundaries of the gait steps of the first gait.
  slider.max = duration;
  var ticks = root.querySelector('.gv-ticks');
  gaits[0].data.steps.forEach(function (s) {
    var tick = document.createElement('div');
    tick.className = 'gv-tick';
    tick.style.left = (100 * s.t / duration) + '%';
    tick.title = 'step ' + s.step + ' starts at ' + s.t.toFixed(3) + ' s';
    if (s.step % 2 === 1) tick.innerHTML = '<span>' + s.step + '</span>';
    ticks.appendChild(tick);
  });

  // The last frame at or before t (the recorded pose, not interpolated).
  function frameAt(times, t) {
    var lo = 0, hi = times.length - 1;
    if (t <= times[0]) return 0;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (times[mid] <= t + 1e-9) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  var orbit = new THREE.OrbitControls(camera, renderer.domElement);
  var time = 0, playing = true, lastClock = null;
  var target = new THREE.Vector3();

  function show(g, f) {
    var p = g.data.pose[f];
    g.meshes.forEach(function (mesh, i) {
      var b = i * PART_STRIDE;
      mesh.position.set(p[b], p[b + 1], p[b + 2]);
      mesh.quaternion.set(p[b + 4], p[b + 5], p[b + 6], p[b + 3]);
      var leg = mesh.userData.leg;
      if (leg >= 0) mesh.material = g.data.contact[f][leg] ? g.touching : g.material;
    });
    g.trail.setDrawRange(0, f + 1);
    g.prints.forEach(function (geometry, l) { geometry.setDrawRange(0, g.printCount[f][l]); });
    g.frame = f;
  }

  function setTime(t) {
    time = Math.min(Math.max(t, 0), duration);
    gaits.forEach(function (g) { show(g, frameAt(g.data.t, time)); });
    var g0 = gaits[0];
    var step = g0.data.step[g0.frame];
    slider.value = time;
    statusText.textContent = 't = ' + time.toFixed(2) + ' s, ' +
        (step > 0 ? 'step ' + step + ' of ' + g0.data.step_count : 'settling');
    clock.textContent = time.toFixed(2) + ' s   ' + (step > 0 ? 'step ' + step : 'settling');
    root.setAttribute('data-time', time.toFixed(4));
    root.setAttribute('data-frame', g0.frame);
    root.setAttribute('data-step', step);
    if (followBox.checked) {
      var p = g0.data.pose[g0.frame];
      var next = new THREE.Vector3(p[0], p[1] + g0.group.position.y, 0.1);
      camera.position.add(next.clone().sub(orbit.target));
      orbit.target.copy(next);
    }
    target.copy(orbit.target);
  }

  function setPlaying(on) {
    playing = on;
    playButton.textContent = on ? 'Pause' : 'Play';
    root.setAttribute('data-playing', on ? '1' : '0');
    lastClock = null;
  }

  function resize() {
    var w = holder.clientWidth || 640, h = holder.clientHeight || 360;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }

  // Camera: looking at the first gait from the front-left, all gaits in view.
  var first = gaits[0].data.pose[0];
  var spread = data.layout === 'ghost' ? 0 : (gaits.length - 1) * SIDE_GAP;
  orbit.target.set(first[0], first[1] - spread / 2, 0.1);
  camera.position.set(first[0] - 0.55 - spread * 0.5, first[1] - 0.75 - spread * 1.2,
                      0.45 + spread * 0.3);
  if (gaits.length > 1 && data.layout !== 'ghost') followBox.checked = false;
  orbit.update();

  playButton.addEventListener('click', function () { setPlaying(!playing); });
  slider.addEventListener('input', function () { setPlaying(false); setTime(+slider.value); });
  window.addEventListener('resize', resize);

  function applyHash() {
    var hash = window.location.hash.replace(/^#/, '');
    if (!hash) return;
    hash.split('&').forEach(function (item) {
      var kv = item.split('=');
      if (kv[0] === 't') setTime(parseFloat(kv[1]) || 0);
      if (kv[0] === 'paused') setPlaying(false);
      if (kv[0] === 'speed') speedSelect.value = kv[1];
      if (kv[0] === 'follow') followBox.checked = kv[1] !== '0';
    });
  }

  function tick(clock) {
    if (playing) {
      if (lastClock !== null) {
        var t = time + (clock - lastClock) / 1000 * parseFloat(speedSelect.value);
        setTime(t > duration ? 0 : t);
      }
      lastClock = clock;
    }
    orbit.update();
    renderer.render(scene, camera);
    window.requestAnimationFrame(tick);
  }

  resize();
  setPlaying(true);
  setTime(0);
  applyHash();
  window.addEventListener('hashchange', applyHash);
  renderer.render(scene, camera);
  window.requestAnimationFrame(tick);

  // For scripts (tests, the video renderer): set the time and draw at once.
  window.gaitoptViewer = {
    duration: duration,
    setTime: function (t) { setPlaying(false); setTime(t); orbit.update();
                            renderer.render(scene, camera); },
    time: function () { return time; },
    frames: function () { return gaits.map(function (g) { return g.frame; }); },
    pose: function (k, part) {
      var g = gaits[k]; var b = part * PART_STRIDE;
      return Array.prototype.slice.call(g.data.pose[g.frame], b, b + PART_STRIDE);
    },
    row: function (k) { return gaits[k].data.row[gaits[k].frame]; },
  };
  root.setAttribute('data-ready', '1');
})();
