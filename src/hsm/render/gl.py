"""OpenGL renderer: moderngl on a headless EGL context (Mesa llvmpipe where there is no GPU).

A depth pass per light fills a shadow map (the sky directions once per image
sheet, the key light once per view); one shading pass then writes the colour
and the item index of every pixel. The light-space coordinates are computed per
vertex and the sky loop is unrolled, which keeps llvmpipe's fragment cost low.
Deterministic for a given driver: no time, no randomness, fixed sample positions.
"""

from __future__ import annotations

import os
from typing import Any

import numpy as np

from . import lights
from .cameras import Camera
from .geometry import ViewGeometry
from .post import finish

SKY_MAP = 512
"""Sky shadow-map size (texels); soft light needs no more."""
KEY_MAP = 1536
SUPERSAMPLE = 2
"""Views are shaded at this many times their size and box-filtered down."""
NORMAL_OFFSET = 0.012
"""Metres a shadow lookup is pushed off its surface along the normal (against self-shadowing)."""

_DEPTH_VS = """#version 410
uniform mat4 mvp;
in vec3 in_pos;
void main() { gl_Position = mvp * vec4(in_pos, 1.0); }
"""
_DEPTH_FS = """#version 410
void main() {}
"""


def _shade_shaders(nsky: int) -> tuple[str, str]:
    """Vertex and fragment shader of the shading pass for ``nsky`` sky lights (loops unrolled)."""
    vs = [
        "#version 410",
        "uniform mat4 mvp;",
        f"uniform mat4 sky_mats[{nsky}];",
        "uniform mat4 key_mat;",
        "uniform vec3 eye;",
        "uniform vec3 view_dir;",
        "uniform int ortho;",
        "in vec3 in_pos;",
        "in vec3 in_nrm;",
        "in vec3 in_col;",
        "in float in_item;",
        "out vec3 v_nrm;",
        "out vec3 v_col;",
        "flat out float v_item;",
        "out vec3 v_key;",
        *[f"out vec3 v_sky{i};" for i in range(nsky)],
        "void main() {",
        "  vec3 n = in_nrm;",
        "  vec3 to_eye = ortho == 1 ? -view_dir : normalize(eye - in_pos);",
        "  if (dot(n, to_eye) < 0.0) n = -n;",
        f"  vec4 p = vec4(in_pos + n * {NORMAL_OFFSET}, 1.0);",
        "  v_nrm = n; v_col = in_col; v_item = in_item;",
        "  vec4 q = key_mat * p; v_key = q.xyz * 0.5 + 0.5;",
        *[f"  q = sky_mats[{i}] * p; v_sky{i} = q.xyz * 0.5 + 0.5;" for i in range(nsky)],
        "  gl_Position = mvp * vec4(in_pos, 1.0);",
        "}",
    ]
    fs = [
        "#version 410",
        *[f"uniform sampler2DShadow sky{i};" for i in range(nsky)],
        f"uniform vec3 sky_dirs[{nsky}];",
        "uniform sampler2DShadow key_map;",
        "uniform vec3 key_dir;",
        "uniform vec3 weights;",
        "in vec3 v_nrm;",
        "in vec3 v_col;",
        "flat in float v_item;",
        "in vec3 v_key;",
        *[f"in vec3 v_sky{i};" for i in range(nsky)],
        "layout(location = 0) out vec4 f_color;",
        "layout(location = 1) out float f_item;",
        "void main() {",
        "  vec3 n = normalize(v_nrm);",
        "  float sky = 0.0;",
        "  float total = 0.0;",
        "  float d;",
        *[
            f"  d = dot(n, sky_dirs[{i}]); if (d > 0.0) {{ total += d; sky += d * texture(sky{i}, "
            f"vec3(v_sky{i}.xy, v_sky{i}.z - 0.001)); }}"
            for i in range(nsky)
        ],
        "  sky = total > 0.0 ? sky / total : 0.0;",
        "  float key = max(dot(n, key_dir), 0.0) * texture(key_map, vec3(v_key.xy, v_key.z - 0.0005));",
        "  float fill = 0.5 + 0.5 * n.y;",
        "  vec3 albedo = pow(v_col, vec3(2.2));",
        "  vec3 lin = albedo * (weights.x * sky + weights.y * key + weights.z * fill);",
        "  f_color = vec4(pow(clamp(lin, 0.0, 1.0), vec3(1.0 / 2.2)), 1.0);",
        "  f_item = v_item + 1.0;",
        "}",
    ]
    return "\n".join(vs), "\n".join(fs)


_STATE: dict[str, Any] = {}


def _after_fork_in_child() -> None:
    # llvmpipe's worker threads do not survive fork(): a context (or any Mesa state) inherited from
    # the parent would hang the child's first draw, so a forked child of a GL process ray-casts.
    if "ctx" in _STATE:
        _STATE.clear()
        _STATE["error"] = "forked from a process that holds an OpenGL context (its driver threads are gone)"


os.register_at_fork(after_in_child=_after_fork_in_child)


class GLUnavailable(RuntimeError):
    """No OpenGL context could be made (no EGL, no driver, no moderngl); the caller falls back."""


def context() -> Any:
    """The process's headless moderngl context (made once), or :class:`GLUnavailable`."""
    if "ctx" in _STATE:
        return _STATE["ctx"]
    if "error" not in _STATE:
        try:
            import moderngl
        except ImportError as e:
            _STATE["error"] = f"moderngl is not installed ({e})"
        else:
            try:
                make: Any = moderngl.create_standalone_context
                _STATE["ctx"] = make(backend="egl", require=410)
                return _STATE["ctx"]
            except Exception as e:  # glcontext raises a bare Exception when EGL or a driver is missing
                first = str(e).strip().splitlines()[0] if str(e).strip() else e.__class__.__name__
                _STATE["error"] = f"no EGL context ({first})"
    raise GLUnavailable(_STATE["error"])


def describe() -> str:
    """Renderer name for logs, e.g. ``moderngl 5.13.0, EGL, llvmpipe (LLVM 15.0.6, 256 bits)``."""
    import moderngl

    return f"moderngl {getattr(moderngl, '__version__', '?')}, EGL, {context().info['GL_RENDERER']}"


def _programs(ctx: Any, nsky: int) -> tuple[Any, Any]:
    key = f"programs{nsky}"
    if key not in _STATE:
        vs, fs = _shade_shaders(nsky)
        _STATE[key] = (
            ctx.program(vertex_shader=_DEPTH_VS, fragment_shader=_DEPTH_FS),
            ctx.program(vertex_shader=vs, fragment_shader=fs),
        )
    return _STATE[key]


def _vertices(geom: ViewGeometry) -> np.ndarray:
    n = len(geom.positions)
    verts = np.zeros((max(n, 1) * 3, 10), dtype=np.float32)
    if n:
        verts[:, 0:3] = geom.positions.reshape(-1, 3)
        verts[:, 3:6] = np.repeat(geom.normals, 3, axis=0)
        verts[:, 6:9] = np.repeat(geom.colors.astype(np.float32) / 255.0, 3, axis=0)
        verts[:, 9] = np.repeat(geom.item.astype(np.float32), 3)
    return verts


class Session:
    """GL resources of one image sheet: shared sky shadow maps, then one :meth:`render` per view.

    Use as a context manager; everything made is released on exit.
    """

    name = "gl"

    def __init__(self, sky_casters: ViewGeometry, center: np.ndarray, radius: float) -> None:
        import moderngl

        self._mgl = moderngl
        self.ctx = context()
        self.nsky = len(lights.SKY_DIRECTIONS)
        self.depth_prog, self.shade_prog = _programs(self.ctx, self.nsky)
        self.center, self.radius = center, radius
        self._released: list[Any] = []
        self.ctx.enable(moderngl.DEPTH_TEST)
        self.ctx.disable(moderngl.CULL_FACE)
        vbo, n = self._buffer(sky_casters)
        self.sky = [self._shadow_map(vbo, n, d, SKY_MAP) for d in lights.SKY_DIRECTIONS]

    def __enter__(self) -> Session:
        return self

    def __exit__(self, *exc: object) -> None:
        for obj in reversed(self._released):
            obj.release()
        self._released.clear()

    def _keep(self, obj: Any) -> Any:
        self._released.append(obj)
        return obj

    def _buffer(self, geom: ViewGeometry) -> tuple[Any, int]:
        return self._keep(self.ctx.buffer(_vertices(geom).tobytes())), len(geom.positions)

    def _shadow_map(self, vbo: Any, n: int, direction: np.ndarray, size: int) -> tuple[Any, np.ndarray]:
        mgl, ctx = self._mgl, self.ctx
        tex = self._keep(ctx.depth_texture((size, size)))
        tex.compare_func = "<="
        tex.filter = (mgl.LINEAR, mgl.LINEAR)
        tex.repeat_x = tex.repeat_y = False
        fbo = self._keep(ctx.framebuffer(depth_attachment=tex))
        mat = lights.light_matrix(direction, self.center, self.radius)
        fbo.use()
        fbo.clear(depth=1.0)
        if n:
            vao = self._keep(ctx.vertex_array(self.depth_prog, [(vbo, "3f 28x", "in_pos")]))
            self.depth_prog["mvp"].write(mat.T.astype("f4").tobytes())
            ctx.polygon_offset = 1.5, 2.0
            vao.render(mgl.TRIANGLES)
            ctx.polygon_offset = 0.0, 0.0
        return tex, mat

    def render(
        self,
        geom: ViewGeometry,
        key_casters: ViewGeometry,
        cam: Camera,
        key_dir: np.ndarray,
        width: int,
        height: int,
        keys: np.ndarray,
    ) -> tuple[np.ndarray, np.ndarray]:
        """Finished colour ``(height, width, 3)`` uint8 and item index ``(height, width)`` int32 (-1: background).

        Shaded at :data:`SUPERSAMPLE` times the size, then finished (background, outlines from
        ``keys``, box filter) by :func:`hsm.render.post.finish`, which is faster in numpy than in a
        second llvmpipe pass.
        """
        final_w, final_h = width, height
        width, height = width * SUPERSAMPLE, height * SUPERSAMPLE
        mgl, ctx, prog = self._mgl, self.ctx, self.shade_prog
        key_tex, key_mat = self._shadow_map(*self._buffer(key_casters), key_dir, KEY_MAP)
        vbo, n = self._buffer(geom)
        color = self._keep(ctx.texture((width, height), 4))
        item = self._keep(ctx.texture((width, height), 1, dtype="f4"))
        depth = self._keep(ctx.depth_renderbuffer((width, height)))
        fbo = self._keep(ctx.framebuffer(color_attachments=[color, item], depth_attachment=depth))
        fbo.use()
        fbo.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        for k, (tex, _mat) in enumerate(self.sky):
            tex.use(location=k)
            prog[f"sky{k}"].value = k
        key_tex.use(location=self.nsky)
        prog["key_map"].value = self.nsky
        prog["sky_mats"].write(np.stack([m.T for _t, m in self.sky]).astype("f4").tobytes())
        prog["sky_dirs"].write(lights.SKY_DIRECTIONS.astype("f4").tobytes())
        prog["key_mat"].write(key_mat.T.astype("f4").tobytes())
        prog["key_dir"].value = tuple(float(x) for x in key_dir)
        prog["eye"].value = tuple(float(x) for x in cam.eye)
        prog["view_dir"].value = tuple(float(x) for x in cam.forward)
        prog["ortho"].value = int(cam.is_ortho)
        prog["weights"].value = (lights.SKY_WEIGHT, lights.KEY_WEIGHT, lights.FILL_WEIGHT)
        prog["mvp"].write(cam.view_projection().T.astype("f4").tobytes())
        if n:
            # depth pre-pass, then shade each pixel once (llvmpipe's fragment work is the cost)
            depth_vao = self._keep(ctx.vertex_array(self.depth_prog, [(vbo, "3f 28x", "in_pos")]))
            self.depth_prog["mvp"].write(cam.view_projection().T.astype("f4").tobytes())
            depth_vao.render(mgl.TRIANGLES)
            vao = self._keep(ctx.vertex_array(prog, [(vbo, "3f 3f 3f 1f", "in_pos", "in_nrm", "in_col", "in_item")]))
            ctx.depth_func = "<="
            vao.render(mgl.TRIANGLES)
            ctx.depth_func = "<"
        rgba = np.frombuffer(color.read(), dtype=np.uint8).reshape(height, width, 4)[::-1]
        ids = np.frombuffer(item.read(), dtype=np.float32).reshape(height, width)[::-1]
        rgb, item_ids = np.ascontiguousarray(rgba[:, :, :3]), np.rint(ids).astype(np.int32) - 1
        rgb, item_ids = finish(rgb, item_ids, keys, SUPERSAMPLE)
        assert rgb.shape[:2] == (final_h, final_w)
        return rgb, item_ids
