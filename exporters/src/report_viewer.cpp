#include "report_viewer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>
#include <utility>

namespace bodymodel::detail::report {
namespace {

std::string coordinate(double v) {
  const double r = std::round(v * 100) / 100;
  return fmt::format("{:.2f}", r == 0 ? 0.0 : r);
}

std::string positionsJson(const Mesh& mesh) {
  std::string s = "[";
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) (s += i || k ? "," : "") += coordinate(mesh.vertices[i][k]);
  return s + "]";
}

// Triangles as vertex indices (quads split along a–c).
std::string trianglesJson(const Mesh& mesh) {
  std::string s = "[";
  bool first = true;
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int t = 0; t + 2 < n; ++t) {
      s += fmt::format("{}{},{},{}", first ? "" : ",", f[0], f[t + 1], f[t + 2]);
      first = false;
    }
  }
  return s + "]";
}

// Each edge of the faces once, as vertex index pairs.
std::string edgesJson(const Mesh& mesh) {
  std::set<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::string s = "[";
  for (const auto& f : mesh.faces) {
    const int n = Mesh::isTriangle(f) ? 3 : 4;
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = f[i], b = f[(i + 1) % n];
      if (!edges.insert(std::minmax(a, b)).second) continue;
      s += fmt::format("{}{},{}", s.size() > 1 ? "," : "", a, b);
    }
  }
  return s + "]";
}

constexpr const char* kViewerScript = R"JS(
(function () {
  "use strict";
  var data = JSON.parse(document.getElementById("viewer-data").textContent);
  var canvas = document.getElementById("viewer");
  var note = document.getElementById("viewer-note");
  var gl = canvas.getContext("webgl", {preserveDrawingBuffer: true, antialias: true}) ||
           canvas.getContext("experimental-webgl", {preserveDrawingBuffer: true});
  if (!gl) { note.textContent = "This browser gives no WebGL: the 3-D view cannot be drawn here (the figures below do not need it)."; return; }

  // Centre and size of the body, so that it fills the view.
  var lo = [Infinity, Infinity, Infinity], hi = [-Infinity, -Infinity, -Infinity];
  var sp = data.surface.positions;
  for (var i = 0; i < sp.length; i += 3) for (var k = 0; k < 3; ++k) { lo[k] = Math.min(lo[k], sp[i + k]); hi[k] = Math.max(hi[k], sp[i + k]); }
  var centre = [(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2];
  var radius = 0.5 * Math.sqrt(Math.pow(hi[0] - lo[0], 2) + Math.pow(hi[1] - lo[1], 2) + Math.pow(hi[2] - lo[2], 2)) || 1;

  // Vertex normals of the surface: the sum of its triangles' area-weighted normals.
  var tris = data.surface.triangles, normals = new Float32Array(sp.length);
  for (i = 0; i < tris.length; i += 3) {
    var a = 3 * tris[i], b = 3 * tris[i + 1], c = 3 * tris[i + 2];
    var u = [sp[b] - sp[a], sp[b + 1] - sp[a + 1], sp[b + 2] - sp[a + 2]], v = [sp[c] - sp[a], sp[c + 1] - sp[a + 1], sp[c + 2] - sp[a + 2]];
    var n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
    [a, b, c].forEach(function (o) { for (var k = 0; k < 3; ++k) normals[o + k] += n[k]; });
  }

  function shader(type, text) {
    var s = gl.createShader(type);
    gl.shaderSource(s, text);
    gl.compileShader(s);
    return s;
  }
  var program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER,
    "attribute vec3 p; attribute vec3 n; uniform mat3 r; uniform vec3 c; uniform vec3 s;" +
    "varying vec3 vn; void main() { vec3 q = r * (p - c); vn = r * n;" +
    " gl_Position = vec4(q.x * s.x, q.y * s.y, -q.z * s.z, 1.0); }"));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER,
    "precision mediump float; varying vec3 vn; uniform vec3 colour; uniform float lit;" +
    "void main() { float d = lit > 0.5 ? 0.3 + 0.7 * abs(normalize(vn).z) : 1.0; gl_FragColor = vec4(colour * d, 1.0); }"));
  gl.linkProgram(program);
  gl.useProgram(program);
  var loc = {p: gl.getAttribLocation(program, "p"), n: gl.getAttribLocation(program, "n")};
  ["r", "c", "s", "colour", "lit"].forEach(function (u) { loc[u] = gl.getUniformLocation(program, u); });

  function buffer(target, array) {
    var b = gl.createBuffer();
    gl.bindBuffer(target, b);
    gl.bufferData(target, array, gl.STATIC_DRAW);
    return b;
  }
  function indexArray(list) { return list.length && Math.max.apply(null, list) > 65535 ? null : new Uint16Array(list); }
  function mesh(positions, normalArray, indices, mode) {
    var idx = indexArray(indices);
    if (!idx) return null;  // WebGL 1 indexes 16-bit: larger meshes are not drawn
    return {p: buffer(gl.ARRAY_BUFFER, new Float32Array(positions)), n: buffer(gl.ARRAY_BUFFER, normalArray || new Float32Array(positions.length)),
            i: buffer(gl.ELEMENT_ARRAY_BUFFER, idx), count: idx.length, mode: mode};
  }
  var layers = {
    surface: mesh(sp, normals, tris, gl.TRIANGLES),
    low: mesh(data.low.positions, null, data.low.edges, gl.LINES),
    high: mesh(data.high.positions, null, data.high.edges, gl.LINES)
  };
  var colours = {surface: [0.78, 0.8, 0.86], low: [0.75, 0.1, 0.1], high: [0.15, 0.25, 0.55]};

  // The user's turn of the body: yaw about the screen's vertical, pitch about its horizontal.
  // At rest it is the side view: x to the right, z up, seen from the fish's left.
  var yaw = -0.35, pitch = 0.3, zoom = 1;
  function rotation() {
    var cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), spn = Math.sin(pitch);
    // camera = Rx(pitch) * Ry(yaw) * B, B: (x, y, z) -> (x, z, -y); column-major for WebGL
    var B = [[1, 0, 0], [0, 0, 1], [0, -1, 0]];
    var Ry = [[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]], Rx = [[1, 0, 0], [0, cp, -spn], [0, spn, cp]];
    function mul(A, C) { var M = [[0, 0, 0], [0, 0, 0], [0, 0, 0]]; for (var r = 0; r < 3; ++r) for (var c = 0; c < 3; ++c) for (var k = 0; k < 3; ++k) M[r][c] += A[r][k] * C[k][c]; return M; }
    var M = mul(Rx, mul(Ry, B));
    return new Float32Array([M[0][0], M[1][0], M[2][0], M[0][1], M[1][1], M[2][1], M[0][2], M[1][2], M[2][2]]);
  }
  function draw() {
    gl.viewport(0, 0, canvas.width, canvas.height);
    gl.clearColor(1, 1, 1, 1);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
    gl.enable(gl.DEPTH_TEST);
    // The body's bounding sphere spans the canvas's longer side.
    var aspect = canvas.width / canvas.height, s = 0.95 * zoom / radius;
    gl.uniformMatrix3fv(loc.r, false, rotation());
    gl.uniform3fv(loc.c, centre);
    gl.uniform3fv(loc.s, [aspect >= 1 ? s : s * aspect, aspect >= 1 ? s * aspect : s, 0.5 / radius]);
    ["surface", "low", "high"].forEach(function (name) {
      var m = layers[name], box = document.getElementById("show-" + name);
      if (!m || (box && !box.checked)) return;
      gl.enable(gl.POLYGON_OFFSET_FILL);
      gl.polygonOffset(1, 1);  // the wireframes stay visible on the surface
      gl.uniform3fv(loc.colour, colours[name]);
      gl.uniform1f(loc.lit, m.mode === gl.TRIANGLES ? 1 : 0);
      gl.bindBuffer(gl.ARRAY_BUFFER, m.p);
      gl.vertexAttribPointer(loc.p, 3, gl.FLOAT, false, 0, 0);
      gl.enableVertexAttribArray(loc.p);
      gl.bindBuffer(gl.ARRAY_BUFFER, m.n);
      gl.vertexAttribPointer(loc.n, 3, gl.FLOAT, false, 0, 0);
      gl.enableVertexAttribArray(loc.n);
      gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, m.i);
      gl.drawElements(m.mode, m.count, gl.UNSIGNED_SHORT, 0);
    });
    canvas.setAttribute("data-drawn", "yes");
  }
  var dragging = null;
  canvas.addEventListener("mousedown", function (e) { dragging = [e.clientX, e.clientY]; e.preventDefault(); });
  window.addEventListener("mouseup", function () { dragging = null; });
  window.addEventListener("mousemove", function (e) {
    if (!dragging) return;
    yaw += (e.clientX - dragging[0]) * 0.01;
    pitch = Math.max(-1.57, Math.min(1.57, pitch + (e.clientY - dragging[1]) * 0.01));
    dragging = [e.clientX, e.clientY];
    draw();
  });
  canvas.addEventListener("wheel", function (e) { zoom = Math.max(0.3, Math.min(8, zoom * Math.exp(-e.deltaY * 0.001))); draw(); e.preventDefault(); });
  ["surface", "low", "high"].forEach(function (name) { var box = document.getElementById("show-" + name); if (box) box.addEventListener("change", draw); });
  document.getElementById("view-reset").addEventListener("click", function () { yaw = -0.35; pitch = 0.3; zoom = 1; draw(); });
  draw();
})();
)JS";

}  // namespace

std::string viewerHtml(const Mesh& surface, const Mesh& low, const Mesh& high) {
  std::string html;
  html += "<div class=\"viewer\"><canvas id=\"viewer\" width=\"900\" height=\"420\"></canvas>\n";
  html += "<p id=\"viewer-note\">Drag to turn the body, use the wheel to zoom. "
          "<label><input type=\"checkbox\" id=\"show-surface\" checked> surface</label> "
          "<label><input type=\"checkbox\" id=\"show-low\" checked> low mesh</label> "
          "<label><input type=\"checkbox\" id=\"show-high\"> high mesh</label> "
          "<button type=\"button\" id=\"view-reset\">reset</button></p></div>\n";
  html += "<script type=\"application/json\" id=\"viewer-data\">";
  html += fmt::format("{{\"surface\":{{\"positions\":{},\"triangles\":{}}},", positionsJson(surface), trianglesJson(surface));
  html += fmt::format("\"low\":{{\"positions\":{},\"edges\":{}}},", positionsJson(low), edgesJson(low));
  html += fmt::format("\"high\":{{\"positions\":{},\"edges\":{}}}}}", positionsJson(high), edgesJson(high));
  html += "</script>\n<script>";
  html += kViewerScript;
  html += "</script>\n";
  return html;
}

}  // namespace bodymodel::detail::report
