// GLSL sources of the renderer. Everything is lit in linear RGB, tone mapped (ACES fit by Narkowicz 2015)
// and gamma encoded with pow(1/2.2) in the shader: the framebuffer is plain RGBA8, not sRGB.
#include "render/shaders.h"

namespace seedwood::editor {

const char* const kGlslVersion = "#version 330 core\n";

const char* const kGlslCommon = R"glsl(
uniform mat4 uViewProj;
uniform vec3 uCameraPos;
uniform vec3 uSunDir;        // unit, towards the sun
uniform vec3 uSunRadiance;   // sun colour * intensity
uniform vec3 uSkyZenith;
uniform vec3 uSkyHorizon;
uniform vec3 uGroundColor;
uniform float uFogDistance;
uniform float uExposure;

const float kPi = 3.14159265;

// Hashes without sine (Dave Hoskins, "Hash without Sine"): stable across drivers.
float hash12(vec2 p) {
  vec3 p3 = fract(vec3(p.xyx) * 0.1031);
  p3 += dot(p3, p3.yzx + 33.33);
  return fract((p3.x + p3.y) * p3.z);
}
float hash13(vec3 p3) {
  p3 = fract(p3 * 0.1031);
  p3 += dot(p3, p3.zyx + 31.32);
  return fract((p3.x + p3.y) * p3.z);
}

// Value noise in [0, 1], tiling with `period` cells (used around branches, where uv.x wraps).
float valueNoise(vec2 p, vec2 period) {
  vec2 i = floor(p);
  vec2 f = p - i;
  vec2 u = f * f * (3.0 - 2.0 * f);
  vec2 i0 = mod(i, period);
  vec2 i1 = mod(i + 1.0, period);
  float a = hash12(i0);
  float b = hash12(vec2(i1.x, i0.y));
  float c = hash12(vec2(i0.x, i1.y));
  float d = hash12(i1);
  return mix(mix(a, b, u.x), mix(c, d, u.x), u.y);
}
float valueNoise(vec2 p) { return valueNoise(p, vec2(65536.0)); }

// Four octaves, rotated to hide the grid.
float fbm(vec2 p) {
  const mat2 kRotate = mat2(0.8, 0.6, -0.6, 0.8);
  float sum = 0.0, amplitude = 0.5;
  for (int i = 0; i < 4; ++i) {
    sum += amplitude * valueNoise(p);
    p = kRotate * p * 2.03 + 17.1;
    amplitude *= 0.5;
  }
  return sum / 0.9375;
}

// Radiance of the sky in direction `dir` (unit): gradient, warm haze around the sun; below the horizon a
// slightly darker haze, so the far ground and the fog blend into it.
vec3 skyRadiance(vec3 dir) {
  float up = clamp(dir.z, 0.0, 1.0);
  vec3 sky = mix(uSkyHorizon, uSkyZenith, pow(up, 0.4));
  if (dir.z < 0.0) sky = uSkyHorizon * mix(1.0, 0.8, clamp(-dir.z * 3.0, 0.0, 1.0));
  float mu = max(dot(dir, uSunDir), 0.0);
  float haze = 1.0 - 0.7 * up;
  // mu^5 and mu^48 by multiplications: pow is exp2(y log2 x), several times dearer on a software renderer.
  float mu2 = mu * mu, mu3 = mu2 * mu, mu6 = mu3 * mu3, mu12 = mu6 * mu6, mu24 = mu12 * mu12;
  sky += uSunRadiance * (0.05 * mu3 * mu2 + 0.12 * mu24 * mu24) * haze;
  return sky;
}

// Hemispheric ambient: sky light from above, light bounced off the ground from below.
vec3 ambientLight(vec3 n) {
  vec3 skyLight = 1.4 * mix(uSkyHorizon, uSkyZenith, 0.4);
  vec3 bounce = mix(uGroundColor, vec3(dot(uGroundColor, vec3(1.0 / 3.0))), 0.5);   // half desaturated
  vec3 groundLight = 1.5 * bounce * (uSunRadiance * max(uSunDir.z, 0.0) + skyLight);
  return mix(groundLight, skyLight, 0.5 + 0.5 * n.z);
}
)glsl";

const char* const kGlslLighting = R"glsl(
uniform mat4 uLightViewProj;
uniform sampler2DShadow uShadowMap;
uniform bool uShadowsOn;
uniform float uShadowTexelWorld;   // m covered by one shadow texel
uniform int uShadowFilter;         // kernel radius in taps: 1 = 3x3, 0 = one (the cheap mode of software GL)

// Fraction of sunlight reaching `worldPos`: 3x3 taps, each a hardware 2x2 PCF. `normal` faces the sun side
// of the receiver; offsetting along it (normal offset) removes acne without peter-panning.
float sunShadow(vec3 worldPos, vec3 normal) {
  if (!uShadowsOn) return 1.0;
  float slope = 1.0 - clamp(dot(normal, uSunDir), 0.0, 1.0);
  vec3 p = worldPos + normal * uShadowTexelWorld * (0.6 + 1.4 * slope);
  vec3 s = (uLightViewProj * vec4(p, 1.0)).xyz * 0.5 + 0.5;
  if (any(lessThan(s.xy, vec2(0.0))) || any(greaterThan(s.xy, vec2(1.0)))) return 1.0;
  vec2 texel = 1.0 / vec2(textureSize(uShadowMap, 0));
  float lit = 0.0;
  for (int y = -uShadowFilter; y <= uShadowFilter; ++y)
    for (int x = -uShadowFilter; x <= uShadowFilter; ++x)
      lit += texture(uShadowMap, vec3(s.xy + vec2(x, y) * texel * 1.25, s.z - 0.0004));
  float side = float(2 * uShadowFilter + 1);
  return lit / (side * side);
}

// Aerial perspective: exponential fog towards the sky radiance seen in the same direction.
vec3 applyFog(vec3 color, vec3 worldPos, float extraFog) {
  vec3 d = worldPos - uCameraPos;
  float dist = length(d);
  float fog = max(1.0 - exp(-dist / uFogDistance), extraFog);
  vec3 dir = d / max(dist, 1e-4);
  return mix(color, skyRadiance(dir), fog);
}

// Linear scene radiance to display value: exposure, ACES fit, gamma 2.2.
vec4 displayColor(vec3 radiance, float alpha) {
  vec3 c = radiance * uExposure;
  c = (c * (2.51 * c + 0.03)) / (c * (2.43 * c + 0.59) + 0.14);
  return vec4(pow(clamp(c, 0.0, 1.0), vec3(1.0 / 2.2)), alpha);
}
)glsl";

const char* const kGlslLeafShape = R"glsl(
// Signed coverage of a leaf quad, > 0 inside, in units of the quad's half width. uv: (0,0) base-left ..
// (1,1) tip-right. shape: 0 needle (thin lanceolate), 0.5 elliptic, 1 round, blended in between.
// Blade half-width along its length t is a beta profile W * t^a (1-t)^b, normalised to peak at W.
float leafSilhouette(vec2 uv, float shape) {
  const float kPetiole = 0.08;               // share of the quad's length taken by the stalk
  const vec3 kNeedle = vec3(0.45, 1.30, 0.30);   // a, b, W
  const vec3 kElliptic = vec3(0.60, 0.85, 0.90);
  const vec3 kRound = vec3(0.50, 0.55, 0.98);
  vec3 k = shape < 0.5 ? mix(kNeedle, kElliptic, shape * 2.0) : mix(kElliptic, kRound, shape * 2.0 - 1.0);
  float x = abs(uv.x * 2.0 - 1.0);
  float t = (uv.y - kPetiole) / (1.0 - kPetiole);
  float tc = clamp(t, 0.0, 1.0);
  // W t^a (1-t)^b / peak as one exp2 of logarithms (pow is exp2(y log2 x): 4 pows cost twice as much on a
  // software renderer); t is kept off 0 and 1, where the blade test below is false anyway.
  float logPeak = k.x * log2(k.x / (k.x + k.y)) + k.y * log2(k.y / (k.x + k.y));
  float halfWidth = k.z * exp2(k.x * log2(max(tc, 1e-7)) + k.y * log2(max(1.0 - tc, 1e-7)) - logPeak);
  float blade = t > 0.0 && t < 1.0 ? halfWidth - x : -1.0;
  float petiole = uv.y < kPetiole + 0.03 ? 0.045 * (1.0 - shape * 0.3) - x : -1.0;
  return max(blade, petiole);
}
)glsl";

const char* const kGlslMeshOutput = R"glsl(
uniform float uColorVariation;   // leaves: +-share of brightness/hue jitter per 40 cm cell
out vec3 vWorldPos;
out vec3 vNormal;
out vec2 vUv;
out vec4 vColor;
out float vShape;                // colour alpha: the leaf shape, for the shadow pass
// Every tree vertex stage ends here, whichever path placed the vertex in the world.
void emitMeshVertex(vec3 worldPos, vec3 normal, vec2 uv, vec4 rgba) {
  vWorldPos = worldPos;
  vNormal = normal;
  vUv = uv;
  vec3 color = rgba.rgb;
  if (uColorVariation > 0.0) {
    float h = hash13(floor(worldPos * 2.5));
    float g = hash13(floor(worldPos * 2.5) + 71.3);
    color *= 1.0 + uColorVariation * (2.0 * h - 1.0);
    color.r *= 1.0 + 1.5 * uColorVariation * (2.0 * g - 1.0);   // towards yellow or blue-green
  }
  vColor = vec4(color, rgba.a);
  vShape = rgba.a;
  gl_Position = uViewProj * vec4(worldPos, 1.0);
}
)glsl";

const char* const kMeshVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aColor;
void main() { emitMeshVertex(aPosition, aNormal, aUv, aColor); }
)glsl";

const char* const kGlslPalette = R"glsl(
// The branch palette (docs/gpu-path.md): three RGBA32F texels per entry, the tree's entries from uPaletteBase:
// rotation quaternion (x, y, z, w); translation (xyz); bark shift (xyz).
uniform samplerBuffer uPalette;
uniform int uPaletteBase;
vec3 rotateByQuaternion(vec4 q, vec3 v) {
  vec3 c = cross(q.xyz, v);
  return v + 2.0 * (q.w * c + cross(q.xyz, c));
}
vec4 paletteRotation(uint bone) { return texelFetch(uPalette, 3 * (uPaletteBase + int(bone))); }
vec3 paletteTranslation(uint bone) { return texelFetch(uPalette, 3 * (uPaletteBase + int(bone)) + 1).xyz; }
vec3 paletteBarkShift(uint bone) { return texelFetch(uPalette, 3 * (uPaletteBase + int(bone)) + 2).xyz; }
)glsl";

const char* const kGlslPackedRest = R"glsl(
// The compact rest-mesh vertices (core/mesh/packed_rest_mesh.h, docs/gpu-path.md): positions unsigned 16-bit
// normalised in the tree's rest box, unit vectors as octahedral signed 16-bit normalised pairs, sizes and
// bark uv as half floats (GL does the normalisation and the half floats; core's decodeOctahedral is this code).
uniform vec3 uBoxMin;
uniform vec3 uBoxExtent;
vec3 restPosition(vec3 unit) { return uBoxMin + unit * uBoxExtent; }
vec3 octahedralDecode(vec2 e) {
  vec3 v = vec3(e, 1.0 - abs(e.x) - abs(e.y));
  float t = max(-v.z, 0.0);
  v.x += v.x >= 0.0 ? -t : t;
  v.y += v.y >= 0.0 ? -t : t;
  return normalize(v);
}
)glsl";

const char* const kRestBarkVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;   // tree-local rest, unorm16 in the box
layout(location = 1) in vec2 aNormal;     // octahedral
layout(location = 2) in vec2 aUv;         // half floats
layout(location = 3) in vec4 aColor;
layout(location = 4) in uint aBone;
void main() {
  vec4 q = paletteRotation(aBone);
  vec3 world = rotateByQuaternion(q, restPosition(aPosition)) + paletteTranslation(aBone) + paletteBarkShift(aBone);
  emitMeshVertex(world, rotateByQuaternion(q, octahedralDecode(aNormal)), aUv, aColor);
}
)glsl";

const char* const kRestLeafVertexShader = R"glsl(
// One instance per leaf quad, drawn as a 4-vertex strip; the quad is rebuilt as core/mesh/build_mesh.cpp's
// writeLeaf does (core/mesh/pose_rest_mesh.cpp is this code on the CPU).
layout(location = 0) in vec3 aPoint;           // attachment point (tree-local rest), unorm16 in the box
layout(location = 1) in vec2 aTangent;         // branch tangent there, octahedral
layout(location = 2) in vec2 aLean;            // leaf direction before the droop (unit; times uDroopCos)
layout(location = 3) in vec2 aAcross;          // side when the leaf points along the branch
layout(location = 4) in uint aBone;
layout(location = 5) in vec4 aColor;
layout(location = 6) in vec2 aSize;            // quad length, half width (m, half floats)
uniform float uDroopSin;
uniform float uDroopCos;
void main() {
  // Strip (0,1) (0,0) (1,1) (1,0): counter-clockwise like the CPU quads, split along the same diagonal.
  vec2 uv = vec2(float(gl_VertexID >> 1), float(1 - (gl_VertexID & 1)));
  vec4 q = paletteRotation(aBone);
  vec3 p = rotateByQuaternion(q, restPosition(aPoint)) + paletteTranslation(aBone);
  vec3 t = rotateByQuaternion(q, octahedralDecode(aTangent));
  vec3 u = rotateByQuaternion(q, octahedralDecode(aLean) * uDroopCos);
  u.z -= uDroopSin;
  vec3 c = cross(u, t);
  float uu = dot(u, u), cc = dot(c, c);
  vec3 dir = u * inversesqrt(uu);
  vec3 side = cc > 1e-8 * uu ? c * inversesqrt(cc) : rotateByQuaternion(q, octahedralDecode(aAcross));
  vec3 normal = cross(side, dir);
  if (normal.z < 0.0) normal = -normal;
  vec3 world = p + (uv.y * aSize.x) * dir + ((2.0 * uv.x - 1.0) * aSize.y) * side;
  emitMeshVertex(world, normal, uv, aColor);
}
)glsl";

const char* const kBarkFragmentShader = R"glsl(
in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vColor;
out vec4 fragColor;

// Bark relief in [0, 1]: plates (1) split by furrows (0) that run along the branch and wander, with
// occasional cracks across the plates. uv.x wraps once around the branch, uv.y advances one
// circumference per unit; kAround is an integer so the pattern closes around the branch.
const float kAround = 11.0;
float barkRelief(vec2 uv) {
  const vec2 kWrap = vec2(kAround, 65536.0);
  vec2 p = vec2(uv.x * kAround, uv.y * 2.6);
  float wander = 0.9 * valueNoise(p * vec2(1.0, 0.55), kWrap)
               + 0.45 * valueNoise(p * vec2(2.0, 1.4) + 3.7, 2.0 * kWrap);
  float s = p.x + wander;
  float plate = smoothstep(0.05, 0.55, 1.0 - abs(2.0 * fract(s) - 1.0));
  // Cracks across a plate: wavy, at a random phase per plate, about two in three present.
  float column = mod(floor(s), kAround);
  float y = p.y * 1.1 + hash12(vec2(column, 3.0)) + 0.3 * valueNoise(vec2(s * 3.0, p.y * 2.0), 3.0 * kWrap);
  float c = fract(y);
  float present = step(0.35, hash12(vec2(column, floor(y + 0.5))));
  float crack = mix(1.0, smoothstep(0.0, 0.07, min(c, 1.0 - c)), present);
  float fibres = valueNoise(vec2(s * 5.0, p.y * 2.5), 5.0 * kWrap);
  float rough = valueNoise(p * vec2(7.0, 11.0), 7.0 * kWrap);
  return plate * mix(0.45, 1.0, crack) * mix(0.65, 1.0, fibres) * mix(0.85, 1.0, rough);
}

// Change of uv per pixel, treating the wrap of uv.x at the seam as continuous.
vec2 wrappedDerivative(vec2 d) { return vec2(d.x - floor(d.x + 0.5), d.y); }

void main() {
  vec3 n = normalize(vNormal);
  vec2 duvdx = wrappedDerivative(dFdx(vUv)), duvdy = wrappedDerivative(dFdy(vUv));
  // Fade the pattern out where it is smaller than a pixel (thin twigs, far trees).
  float footprint = max(abs(duvdx.x) + abs(duvdy.x), 0.3 * (abs(duvdx.y) + abs(duvdy.y))) * kAround;
  float detail = 1.0 - smoothstep(0.2, 0.7, footprint);
  float relief = mix(0.75, barkRelief(vUv), detail);

  // Bump: relief gradient in uv by finite differences, carried to the surface by the cotangent frame
  // from screen-space derivatives (Schueler 2013), so no tangents are needed in the mesh.
  vec3 dpdx = dFdx(vWorldPos), dpdy = dFdy(vWorldPos);
  vec3 dpdyPerp = cross(dpdy, n), dpdxPerp = cross(n, dpdx);
  vec3 t = dpdyPerp * duvdx.x + dpdxPerp * duvdy.x;
  vec3 b = dpdyPerp * duvdx.y + dpdxPerp * duvdy.y;
  float frameScale = inversesqrt(max(max(dot(t, t), dot(b, b)), 1e-20));
  const float kStep = 0.01;
  float dhdu = (barkRelief(vUv + vec2(kStep / kAround, 0.0)) - barkRelief(vUv)) / kStep;
  float dhdv = (barkRelief(vUv + vec2(0.0, kStep)) - barkRelief(vUv)) / kStep;
  n = normalize(n - 0.06 * detail * frameScale * (t * dhdu + b * dhdv * 0.2));

  float mottling = fbm(vUv * vec2(kAround, 3.0) * 0.5);
  vec3 albedo = vColor.rgb * mix(0.35, 1.1, relief) * mix(0.8, 1.15, mottling);
  albedo = mix(albedo, vec3(0.16, 0.17, 0.10), 0.25 * smoothstep(0.55, 0.8, mottling));   // lichen

  float ndl = max(dot(n, uSunDir), 0.0);
  float shadow = dot(vNormal, uSunDir) > 0.0 ? sunShadow(vWorldPos, normalize(vNormal)) : 0.0;
  vec3 radiance = albedo * (uSunRadiance * ndl * shadow + ambientLight(n) * mix(0.5, 1.0, relief));
  fragColor = displayColor(applyFog(radiance, vWorldPos, 0.0), 1.0);
}
)glsl";

const char* const kLeafFragmentShader = R"glsl(
in vec3 vWorldPos;
in vec3 vNormal;
in vec2 vUv;
in vec4 vColor;
uniform float uTranslucency;
uniform bool uAlphaToCoverage;
out vec4 fragColor;

void main() {
  float shape = vColor.a;
  float d = leafSilhouette(vUv, shape);
  // Anti-aliased edge: with alpha-to-coverage the alpha becomes MSAA coverage; without it, a hard test.
  float alpha = clamp(d / max(fwidth(d), 1e-5) + 0.5, 0.0, 1.0);
  if (uAlphaToCoverage ? alpha <= 0.0 : d <= 0.0) discard;

  vec3 n = normalize(vNormal);
  if (!gl_FrontFacing) n = -n;
  vec3 v = normalize(uCameraPos - vWorldPos);
  float ndl = dot(n, uSunDir);
  float shadow = sunShadow(vWorldPos, ndl >= 0.0 ? n : -n);

  // Midrib and a hint of lateral veins, lighter than the blade; a darker rim.
  float x = abs(vUv.x * 2.0 - 1.0);
  float veins = smoothstep(0.05, 0.0, x) * 0.25;
  veins += smoothstep(0.1, 0.0, abs(fract((vUv.y - x * 0.5) * 7.0) - 0.5)) * 0.08 * step(0.3, shape);
  vec3 albedo = vColor.rgb * (1.0 + veins) * mix(0.8, 1.0, smoothstep(0.0, 0.25, d));

  vec3 diffuse = uSunRadiance * max(ndl, 0.0);
  // Light through the leaf: yellower, strongest when looking towards the sun.
  float toSun = max(dot(-v, uSunDir), 0.0);
  float forward = toSun * toSun * toSun;
  vec3 transmitted = uSunRadiance * max(-ndl, 0.0) * uTranslucency * (0.45 + 1.2 * forward)
                   * vec3(1.0, 1.1, 0.55);
  vec3 h = normalize(uSunDir + v);
  float nh = max(dot(n, h), 0.0), nh3 = nh * nh * nh, nh6 = nh3 * nh3, nh12 = nh6 * nh6;
  float sheen = 0.04 * nh12 * nh12 * step(0.0, ndl);   // (n.h)^24
  vec3 radiance = albedo * ((diffuse + transmitted) * shadow + ambientLight(n) * 0.85)
                + uSunRadiance * sheen * shadow;
  fragColor = displayColor(applyFog(radiance, vWorldPos, 0.0), uAlphaToCoverage ? alpha : 1.0);
}
)glsl";

const char* const kShadowVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 2) in vec2 aUv;
layout(location = 3) in vec4 aColor;
uniform mat4 uLightViewProj;
out vec2 vUv;
out float vShape;
void main() {
  vUv = aUv;
  vShape = aColor.a;
  gl_Position = uLightViewProj * vec4(aPosition, 1.0);
}
)glsl";

const char* const kShadowBarkFragmentShader = R"glsl(
void main() {}
)glsl";

const char* const kShadowLeafFragmentShader = R"glsl(
in vec2 vUv;
in float vShape;
void main() {
  if (leafSilhouette(vUv, vShape) <= 0.0) discard;
}
)glsl";

const char* const kSkyVertexShader = R"glsl(
out vec2 vNdc;
void main() {
  const vec2 kCorners[3] = vec2[3](vec2(-1.0, -1.0), vec2(3.0, -1.0), vec2(-1.0, 3.0));
  vNdc = kCorners[gl_VertexID];
  gl_Position = vec4(vNdc, 1.0, 1.0);   // depth 1: drawn last, only where nothing else is
}
)glsl";

const char* const kSkyFragmentShader = R"glsl(
in vec2 vNdc;
uniform mat4 uInvViewProj;
out vec4 fragColor;
void main() {
  vec4 far = uInvViewProj * vec4(vNdc, 1.0, 1.0);
  vec3 dir = normalize(far.xyz / far.w - uCameraPos);
  vec3 radiance = skyRadiance(dir);
  float mu = dot(dir, uSunDir);
  radiance += uSunRadiance * 6.0 * smoothstep(0.99984, 0.99992, mu);  // disk ~1.5 degrees wide (3x real)
  // A little dither against banding in the smooth gradient.
  radiance *= 1.0 + (hash12(gl_FragCoord.xy) - 0.5) / 255.0;
  fragColor = displayColor(radiance, 1.0);
}
)glsl";

const char* const kGroundVertexShader = R"glsl(
uniform vec2 uGroundCenter;
uniform float uGroundRadius;
out vec3 vWorldPos;
void main() {
  const vec2 kCorners[4] = vec2[4](vec2(-1.0, -1.0), vec2(1.0, -1.0), vec2(-1.0, 1.0), vec2(1.0, 1.0));
  vWorldPos = vec3(uGroundCenter + kCorners[gl_VertexID] * uGroundRadius, 0.0);
  gl_Position = uViewProj * vec4(vWorldPos, 1.0);
}
)glsl";

const char* const kGroundFragmentShader = R"glsl(
in vec3 vWorldPos;
uniform vec2 uGroundCenter;
uniform float uGroundRadius;
out vec4 fragColor;
void main() {
  vec2 p = vWorldPos.xy;
  float meadow = fbm(p * 0.05);          // 20 m patches of greener and drier grass
  float patches = fbm(p * 0.3 + 13.7);   // bare soil spots
  float tufts = valueNoise(p * 7.0) * 0.6 + valueNoise(p * 23.0) * 0.4;
  float tuftDetail = 1.0 - smoothstep(0.15, 0.6, length(fwidth(p)) * 7.0);

  vec3 dryGrass = uGroundColor * vec3(1.7, 1.45, 1.2);
  vec3 soil = vec3(0.10, 0.07, 0.045);
  vec3 albedo = mix(uGroundColor, dryGrass, smoothstep(0.3, 0.8, meadow));
  albedo = mix(albedo, soil, smoothstep(0.66, 0.9, patches) * 0.55);
  albedo *= mix(1.0, 0.7 + 0.6 * tufts, tuftDetail);

  vec3 n = vec3(0.0, 0.0, 1.0);
  float shadow = sunShadow(vWorldPos, n);
  vec3 radiance = albedo * (uSunRadiance * max(uSunDir.z, 0.0) * shadow + ambientLight(n));
  float edge = smoothstep(0.55, 0.95, length(p - uGroundCenter) / uGroundRadius);
  fragColor = displayColor(applyFog(radiance, vWorldPos, edge), 1.0);
}
)glsl";

const char* const kLineVertexShader = R"glsl(
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec4 aColor;
out vec4 vColor;
void main() {
  vColor = aColor;
  gl_Position = uViewProj * vec4(aPosition, 1.0);
}
)glsl";

const char* const kLineFragmentShader = R"glsl(
in vec4 vColor;
out vec4 fragColor;
void main() {
  fragColor = vec4(pow(vColor.rgb, vec3(1.0 / 2.2)), vColor.a);
}
)glsl";

}  // namespace seedwood::editor
