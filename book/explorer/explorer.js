/* The explorer of the cuspidal book: precomputed data, plotly.js, no network.
 *
 * Data files are scripts that fill window.cuspidalExplorerData[NAME]
 * (written by `python -m cuspidal.explorer`); they are loaded by <script>
 * tags from the folder of this script, so that the page works from a web
 * server and from a file:// URL alike. Nothing is loaded from another host.
 */
(function () {
  "use strict";
  var DATA = (window.cuspidalExplorerData = window.cuspidalExplorerData || {});
  // plotly's basic bundle (scatter only, 1.2 MB) is loaded by the page before
  // this script; the gl3d bundle of the 3D view is loaded only when that view is
  // drawn, and keeps its own instance (P3) so that the two never mix.
  var P = window.Plotly, P3 = null;
  var here = (document.currentScript && document.currentScript.src) || "";
  var BASE = here.slice(0, here.lastIndexOf("/") + 1);

  // The book's names and colours (key.js, written by `python -m cuspidal.explorer` from the
  // notation of the surfaces and the colour key of the book's figures): none is typed here.
  var KEY = null;
  function surfName(n) {
    if (KEY.surfaces[n]) return KEY.surfaces[n].html + (KEY.surfaces[n].in_cad ? "" : "*");
    return n === "level 2" ? KEY.level2.html : n;
  }
  function surfColour(n) {
    return KEY.surfaces[n] ? KEY.surfaces[n].colour : KEY.level2.colour;
  }
  function familyColour(f) { return KEY.families[f] || KEY.families.unresolved; }
  function branchColour(b) { return KEY.curves.F2[b % KEY.curves.F2.length]; }
  // plain text (no HTML) of a surface's name, for the classification table
  function surfText(n) {
    var d = document.createElement("span");
    d.innerHTML = KEY.surfaces[n] ? surfName(n) : n;
    return d.textContent;
  }

  function loadScript(file) {
    return new Promise(function (resolve, reject) {
      var s = document.createElement("script");
      s.src = BASE + file;
      s.onload = resolve;
      s.onerror = function () { reject(new Error("cannot load " + s.src)); };
      document.head.appendChild(s);
    });
  }

  function loadGl3d() {
    if (P3) return Promise.resolve(P3);
    return loadScript("plotly-gl3d.min.js").then(function () {
      P3 = window.Plotly;
      window.Plotly = P;
      return P3;
    });
  }

  function load(name) {
    return new Promise(function (resolve, reject) {
      if (DATA[name]) return resolve(DATA[name]);
      var s = document.createElement("script");
      s.src = BASE + name + ".js";
      s.onload = function () { DATA[name] ? resolve(DATA[name]) : reject(new Error(name)); };
      s.onerror = function () { reject(new Error("cannot load " + s.src)); };
      document.head.appendChild(s);
    });
  }

  function decode(code, q) {
    var xs = [], ys = [], x = 0, y = 0;
    for (var i = 0; i < code.length; i += 2) {
      x += code[i]; y += code[i + 1];
      xs.push(x * q); ys.push(y * q);
    }
    return [xs, ys];
  }

  function el(tag, attrs, text) {
    var e = document.createElement(tag);
    for (var k in attrs || {}) e.setAttribute(k, attrs[k]);
    if (text !== undefined) e.textContent = text;
    return e;
  }

  function fmt(v) { return (Math.round(v * 10000) / 10000).toString(); }

  var PI = Math.PI;
  var piTicks = { tickvals: [-PI, -PI / 2, 0, PI / 2, PI], ticktext: ["-π", "-π/2", "0", "π/2", "π"] };
  // the mode bar only on hover, and only zoom/pan/reset (it would cover the titles)
  // and no button of plotly's that would open another site
  var OFFLINE = { displaylogo: false, responsive: true, showLink: false, showSendToCloud: false,
                  showEditInChartStudio: false };
  var CFG = Object.assign({ displayModeBar: "hover", modeBarButtons: [["zoom2d", "pan2d", "resetScale2d"]] },
                          OFFLINE);

  /* ---------------------------------------------------------------- explorer */
  function Explorer(root, index) {
    this.root = root;
    this.index = index;
    this.q = index.quantum;
    this.slice = null;      // index of the slice
    this.cols = null;       // [{r2, pts: [record]}] of the current slice
    this.ci = 0;            // column (r2) index
    this.pi = 0;            // point (d4) index in the column
    this.build();
  }

  Explorer.prototype.build = function () {
    var self = this, r = this.root;
    r.innerHTML = "";
    var controls = el("div", { "class": "cx-controls" });
    var d3box = el("div", { "class": "cx-d3" });
    d3box.appendChild(el("span", { "class": "cx-label" }, "d\u2083 (zone): "));
    this.index.slices.forEach(function (s, k) {
      var b = el("button", { type: "button", "data-k": String(k), id: "cx-d3-" + k },
                 s.d3 + " (" + (k + 1) + ")");
      b.addEventListener("click", function () { self.setSlice(k); });
      d3box.appendChild(b);
    });
    controls.appendChild(d3box);
    function slider(name, label) {
      var box = el("label", { "class": "cx-slider" });
      box.appendChild(el("span", { "class": "cx-label" }, label + " = "));
      var out = el("output", { id: "cx-" + name + "-value" }, "");
      box.appendChild(out);
      var inp = el("input", { type: "range", min: "0", max: "1", step: "1", value: "0", id: "cx-" + name });
      box.appendChild(inp);
      controls.appendChild(box);
      return [inp, out];
    }
    var a = slider("r2", "r\u2082"), b = slider("d4", "d\u2084");
    this.r2In = a[0]; this.r2Out = a[1]; this.d4In = b[0]; this.d4Out = b[1];
    this.r2In.addEventListener("input", function () { self.setColumn(+self.r2In.value, true); });
    this.d4In.addEventListener("input", function () { self.setPoint(+self.d4In.value); });
    r.appendChild(controls);
    var grid = el("div", { "class": "cx-grid" });
    this.mapDiv = el("div", { "class": "cx-plot", id: "cx-map" });
    this.jointDiv = el("div", { "class": "cx-plot", id: "cx-joint" });
    this.secDiv = el("div", { "class": "cx-plot", id: "cx-section" });
    this.info = el("div", { "class": "cx-info", id: "cx-info" });
    // the classification (a table) in the left column, inside the text column
    // of the page; the map beside it may reach into the margin (full width)
    grid.appendChild(this.info); grid.appendChild(this.mapDiv);
    grid.appendChild(this.jointDiv); grid.appendChild(this.secDiv);
    r.appendChild(grid);
  };

  Explorer.prototype.setSlice = function (k, r2, d4) {
    var self = this;
    var cur = this.current();
    if (r2 === undefined && cur) { r2 = cur.p[1]; d4 = cur.p[2]; }
    return load(this.index.slices[k].file.replace(/\.js$/, "")).then(function (data) {
      self.slice = k;
      var byR2 = {};
      data.points.forEach(function (p) { (byR2[p.p[1]] = byR2[p.p[1]] || []).push(p); });
      self.cols = Object.keys(byR2).map(Number).sort(function (a, b) { return a - b; })
        .map(function (v) { return { r2: v, pts: byR2[v].sort(function (a, b) { return a.p[2] - b.p[2]; }) }; });
      self.points = data.points;
      Array.prototype.forEach.call(self.root.querySelectorAll(".cx-d3 button"), function (b) {
        b.classList.toggle("cx-on", +b.getAttribute("data-k") === k);
      });
      self.r2In.max = String(self.cols.length - 1);
      self.drawMap();
      var ci = self.nearest(self.cols.map(function (c) { return c.r2; }), r2 === undefined ? 0.35 : r2);
      self.ci = ci;
      self.r2In.value = String(ci);
      self.setColumn(ci, false, d4 === undefined ? 0.75 : d4);
    });
  };

  Explorer.prototype.nearest = function (arr, v) {
    var best = 0;
    for (var i = 1; i < arr.length; i++) if (Math.abs(arr[i] - v) < Math.abs(arr[best] - v)) best = i;
    return best;
  };

  Explorer.prototype.current = function () {
    return this.cols ? this.cols[this.ci].pts[this.pi] : null;
  };

  Explorer.prototype.setColumn = function (ci, keepD4, d4) {
    var cur = this.current();
    if (d4 === undefined) d4 = cur ? cur.p[2] : 0.75;
    this.ci = ci;
    var col = this.cols[ci];
    this.r2Out.textContent = fmt(col.r2);
    this.d4In.max = String(col.pts.length - 1);
    var pi = this.nearest(col.pts.map(function (p) { return p.p[2]; }), d4);
    this.d4In.value = String(pi);
    this.setPoint(pi);
  };

  Explorer.prototype.setPoint = function (pi) {
    this.pi = pi;
    var p = this.current();
    this.d4Out.textContent = fmt(p.p[2]);
    this.drawPoint(p);
  };

  Explorer.prototype.select = function (d3k, r2, d4) {
    if (d3k !== this.slice) return this.setSlice(d3k, r2, d4);
    var ci = this.nearest(this.cols.map(function (c) { return c.r2; }), r2);
    this.r2In.value = String(ci);
    this.setColumn(ci, false, d4);
  };

  Explorer.prototype.drawMap = function () {
    var self = this, s = this.index.slices[this.slice];
    var groups = {};
    this.points.forEach(function (p) {
      var g = groups[p.family] = groups[p.family] || { x: [], y: [], text: [] };
      g.x.push(p.p[1]); g.y.push(p.p[2]);
      g.text.push(p.cell ? "(" + p.cell.join(",") + ")" : "boundary");
    });
    var traces = Object.keys(groups).sort().map(function (f) {
      return { type: "scatter", mode: "markers", name: f, x: groups[f].x, y: groups[f].y,
               text: groups[f].text, hovertemplate: "r<sub>2</sub> = %{x}, d<sub>4</sub> = %{y}<br>cell %{text}<extra>" + f + "</extra>",
               marker: { size: 7, symbol: "square", color: familyColour(f) } };
    });
    var seen = {};
    s.curves.forEach(function (c) {
      traces.push({ type: "scatter", mode: "lines", x: c.r2, y: c.d4, name: surfName(c.name),
                    legendgroup: c.name, showlegend: !seen[c.name], hoverinfo: "name",
                    line: { width: 1.5, color: surfColour(c.name), dash: c.name === "level 2" ? "dash" : "solid" } });
      seen[c.name] = true;
    });
    traces.push({ type: "scatter", mode: "markers", x: [0], y: [0], name: "selected", showlegend: false,
                  hoverinfo: "skip", marker: { size: 14, color: "rgba(0,0,0,0)", line: { width: 2.5, color: "#000" } } });
    this.mapSel = traces.length - 1;
    var layout = {
      title: { text: "slice d<sub>3</sub> = " + s.d3 + " (click a point)", font: { size: 13 }, x: 0.01, xanchor: "left" },
      margin: { l: 50, r: 10, t: 40, b: 40 }, height: 430,
      xaxis: { title: { text: "r<sub>2</sub>" }, range: [0, this.index.r2_max] },
      yaxis: { title: { text: "d<sub>4</sub>" }, range: [0, this.index.d4_max] },
      legend: { font: { size: 9 }, orientation: "h", y: -0.24, yanchor: "top" }, hovermode: "closest"
    };
    P.react(this.mapDiv, traces, layout, CFG);
    if (!this.mapBound) {
      this.mapBound = true;
      this.mapDiv.on("plotly_click", function (ev) {
        if (!ev || !ev.points || !ev.points.length) return;
        var pt = ev.points[0];
        if (pt.data.mode !== "markers" || pt.data.name === "selected") return;
        self.select(self.slice, pt.x, pt.y);
      });
    }
  };

  Explorer.prototype.drawPoint = function (p) {
    var q = this.q;
    P.restyle(this.mapDiv, { x: [[p.p[1]]], y: [[p.p[2]]] }, [this.mapSel]);
    // joint space
    var jt = [];
    var legendDone = {};
    p.joint.forEach(function (c) {
      var xy = decode(c.xy, q), key = c.f === "F1" ? "F1" : c.f + c.b;
      jt.push({ type: "scatter", mode: "lines", x: xy[0], y: xy[1], hoverinfo: "skip",
                name: c.f === "F1" ? "F<sub>1</sub> = 0" : "F<sub>2</sub> = 0 (branch " + c.b + ")",
                legendgroup: key,
                showlegend: !legendDone[key],
                line: { color: c.f === "F1" ? KEY.curves.F1 : branchColour(c.b), width: 2, dash: c.f === "F1" ? "dash" : "solid" } });
      legendDone[key] = true;
    });
    function pts(list, name, sym, color, size, text) {
      if (!list.length) return;
      jt.push({ type: "scatter", mode: text ? "text" : "markers", name: name,
                x: list.map(function (v) { return v[0]; }), y: list.map(function (v) { return v[1]; }),
                text: text, textfont: { size: 13, color: "#444" },
                marker: { symbol: sym, size: size, color: color, line: { width: 1, color: "#000" } } });
    }
    pts(p.cusp_conf, "cusp configurations", "star", KEY.curves.cusp, 13);
    pts(p.crossings, "crossings", "square", "#ffffff", 9);
    pts(p.aspects, "aspects", null, null, 0, p.aspects.map(function (_, i) { return "A" + (i + 1); }));
    P.react(this.jointDiv, jt, {
      title: { text: "joint space (θ<sub>2</sub>, θ<sub>3</sub>)", font: { size: 13 }, x: 0.01, xanchor: "left" }, height: 430,
      margin: { l: 50, r: 10, t: 40, b: 40 }, showlegend: true,
      legend: { font: { size: 9 }, orientation: "h", y: -0.22, yanchor: "top" },
      xaxis: Object.assign({ range: [-PI, PI], title: { text: "θ<sub>2</sub>" }, constrain: "domain" }, piTicks),
      yaxis: Object.assign({ range: [-PI, PI], title: { text: "θ<sub>3</sub>" }, scaleanchor: "x", constrain: "domain" }, piTicks)
    }, CFG);
    // section
    var st = [];
    p.section.forEach(function (c) {
      var xy = decode(c.xy, q);
      st.push({ type: "scatter", mode: "lines", x: xy[0], y: xy[1], hoverinfo: "skip",
                name: "image of F<sub>2</sub> branch " + c.b, line: { color: branchColour(c.b), width: 2 } });
    });
    if (p.regions.length) {
      st.push({ type: "scatter", mode: "text", name: "IK solutions", showlegend: false,
                x: p.regions.map(function (v) { return v[0]; }), y: p.regions.map(function (v) { return v[1]; }),
                text: p.regions.map(function (v) { return String(v[2]); }),
                textfont: { size: 14, color: "#000" }, hovertemplate: "%{text} solutions<extra></extra>" });
    }
    function spts(list, name, sym, color) {
      if (!list.length) return;
      st.push({ type: "scatter", mode: "markers", name: name,
                x: list.map(function (v) { return v[0]; }), y: list.map(function (v) { return v[1]; }),
                marker: { symbol: sym, size: 12, color: color, line: { width: 1.2, color: "#000" } } });
    }
    spts(p.cusps, "cusps", "star", KEY.curves.cusp);
    spts(p.nodes, "nodes", "circle-open", KEY.curves.node);
    P.react(this.secDiv, st, {
      title: { text: "workspace section (ρ, z)", font: { size: 13 }, x: 0.01, xanchor: "left" }, height: 430,
      margin: { l: 50, r: 10, t: 40, b: 40 },
      legend: { font: { size: 9 }, orientation: "h", y: -0.22, yanchor: "top" },
      xaxis: { title: { text: "ρ" }, rangemode: "tozero", constrain: "domain" },
      yaxis: { title: { text: "z" }, scaleanchor: "x", constrain: "domain" }
    }, CFG);
    this.drawInfo(p);
  };

  Explorer.prototype.drawInfo = function (p) {
    var c = p.c, box = this.info;
    box.innerHTML = "";
    box.appendChild(el("h4", { id: "cx-cell" },
      "d\u2083 = " + p.p[0] + ", r\u2082 = " + fmt(p.p[1]) + ", d\u2084 = " + fmt(p.p[2]) + ":  " +
      (p.cell ? "cell (" + p.cell.join(",") + ")" : "on a cell boundary")));
    var sw = el("div", { "class": "cx-family" });
    sw.appendChild(el("span", { "class": "cx-swatch", style: "background:" + familyColour(p.family) }));
    sw.appendChild(el("span", {}, " " + p.family));
    box.appendChild(sw);
    if (!c) { box.appendChild(el("p", {}, "not classified: " + p.status)); return; }
    var rows = [
      ["cusp points", c.n_cusps], ["cuspidal", c.n_cusps > 0 ? "yes" : "no"],
      ["IK solutions (max)", c.n_ik_max + (c.n_ik_max === 4 ? " (quaternary)" : " (binary)")],
      ["generic", c.generic ? "yes" : "no"], ["homotopy class", c.homotopy || "—"],
      ["aspects (merged at crossings / strict)", c.n_aspects_merged + " / " + c.n_aspects],
      ["nodes", c.n_nodes], ["regions", c.n_regions + " with " + c.region_counts.join(", ") + " solutions"],
      ["void inside the workspace", c.void ? "yes" : "no"], ["on a separating surface", c.degenerate ? surfText(c.degenerate) : "no"]
    ];
    var t = el("table", { "class": "cx-table" });
    rows.forEach(function (r) {
      var tr = el("tr");
      tr.appendChild(el("th", {}, r[0])); tr.appendChild(el("td", {}, String(r[1])));
      t.appendChild(tr);
    });
    box.appendChild(t);
  };

  /* ---------------------------------------------------------------- 3D view */
  function draw3d(div, s) {
    var traces = [];
    var seen = {};
    s.surfaces.forEach(function (f) {
      var col = surfColour(f.name);
      traces.push({ type: "surface", name: surfName(f.name), x: s.d3, y: s.r2, z: f.z, opacity: 0.55,
                    showscale: false, colorscale: [[0, col], [1, col]], showlegend: !seen[f.name],
                    hovertemplate: surfName(f.name) + "<br>d<sub>3</sub> = %{x}, r<sub>2</sub> = %{y}, d<sub>4</sub> = %{z}<extra></extra>" });
      seen[f.name] = true;
    });
    s.zones.forEach(function (z) {  // the vertical planes d3 = const of the zone boundaries
      traces.push({ type: "surface", name: "zone boundary " + KEY.zones[z.name],
                    x: [[z.d3, z.d3], [z.d3, z.d3]], y: [[0, 1.2], [0, 1.2]], z: [[0, 0], [3, 3]],
                    surfacecolor: [[0, 0], [0, 0]], opacity: 0.15, showscale: false,
                    colorscale: [[0, "#555"], [1, "#555"]], hovertemplate: KEY.zones[z.name] + "<extra></extra>" });
    });
    traces.push({ type: "scatter3d", mode: "markers", name: "105 cell samples",
                  x: s.cells.map(function (c) { return c.p[0]; }), y: s.cells.map(function (c) { return c.p[1]; }),
                  z: s.cells.map(function (c) { return c.p[2]; }), text: s.cells.map(function (c) { return c.label; }),
                  hovertemplate: "cell %{text}<br>(%{x}, %{y}, %{z})<extra></extra>",
                  marker: { size: 3, color: "#000" } });
    traces.push({ type: "scatter3d", mode: "markers+text", name: "Table 4 examples",
                  x: s.examples.map(function (c) { return c.p[0]; }), y: s.examples.map(function (c) { return c.p[1]; }),
                  z: s.examples.map(function (c) { return c.p[2]; }), text: s.examples.map(function (c) { return "(" + c.fig + ")"; }),
                  marker: { size: 6, color: KEY.curves.example, symbol: "diamond" } });
    P3.newPlot(div, traces, {
      height: 620, margin: { l: 0, r: 0, t: 10, b: 0 }, legend: { font: { size: 10 } },
      scene: { xaxis: { title: { text: "d<sub>3</sub>" }, range: [0, 2.4] },
               yaxis: { title: { text: "r<sub>2</sub>" }, range: [0, 1.2] },
               zaxis: { title: { text: "d<sub>4</sub>" }, range: [0, 3] }, aspectmode: "manual",
               aspectratio: { x: 1.4, y: 0.8, z: 1.2 }, camera: { eye: { x: 1.6, y: -1.6, z: 0.9 } } }
    }, Object.assign({ modeBarButtonsToRemove: ["sendDataToCloud"] }, OFFLINE));
  }

  var ready = Promise.resolve();

  // the explorer starts at once (its <div> comes before this script in the
  // page), without waiting for the rest of the page and its scripts
  function startExplorer() {
    var root = document.getElementById("cuspidal-explorer");
    if (!root) return false;
    ready = load("key").then(function (key) {
      KEY = key;
      return load("index");
    }).then(function (index) {
      var ex = new Explorer(root, index);
      window.cuspidalExplorer = ex;
      return ex.setSlice(3, 0.35, 0.75);
    }).then(function () {
      root.setAttribute("data-ready", "1");
      // milliseconds since the navigation started (performance.timeOrigin)
      window.cuspidalExplorerReadyMs = window.performance ? performance.now() : null;
    }).catch(function (err) {
      root.textContent = "The explorer could not start: " + err;
    });
    return true;
  }

  function startRest() {
    // the 3D view (WebGL, costly without a GPU) is drawn only once the explorer
    // is ready and the view comes near the screen, so that it never delays the explorer
    var d3div = document.getElementById("cuspidal-space3d");
    if (d3div) {
      var draw = function () {
        Promise.all([load("space3d"), loadGl3d()]).then(function (r) {
          var s = r[0];
          try { d3div.innerHTML = ""; draw3d(d3div, s); d3div.setAttribute("data-ready", "1"); }
          catch (err) { d3div.textContent = "The 3D view needs WebGL: " + err; }
        }, function (err) { d3div.textContent = "The 3D view could not load: " + err; });
      };
      var when = function () {
        if (!("IntersectionObserver" in window)) return draw();
        var io = new IntersectionObserver(function (entries) {
          if (entries.some(function (e) { return e.isIntersecting; })) { io.disconnect(); draw(); }
        }, { rootMargin: "200px" });
        io.observe(d3div);
      };
      ready.then(when, when);
    }
  }

  var started = startExplorer();
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", function () {
      if (!started) started = startExplorer();
      startRest();
    });
  } else {
    if (!started) startExplorer();
    startRest();
  }
})();
