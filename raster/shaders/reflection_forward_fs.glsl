// Forward pass of the reflections, fragment stage: the shading contract
// (common/shading/shading.glsl) at the reflected surface, seen from u_eye
// (the mirrored camera, or the cube's probe), every light unshadowed (V = 1:
// no shadow lookups in reflections), the ambient unoccluded:
//   diffuse: Σ lambert_direct + lambert_ambient; phong: Σ phong_direct + phong_ambient;
//   emissive: its radiance; mirrors: mirror_ambient of the environment along
//   their reflected ray, the one bounce's end as engines shade a mirror inside
//   a reflection (Whitted's deeper bounces are what this technique lacks),
//   except the mirror this reflection is for (u_own_object), which is not drawn:
//   the planar mirror's own plane, a probe's own sphere seen from inside.
// The radiance is scaled by u_tint (the planar mirror's reflectance; 1 for cubes).
// The material buffer: materials.glsl, prepended.

uniform int u_light_count;
uniform LightParams u_lights[DUO_MAX_LIGHTS];
uniform vec3 u_ambient;  // the environment's mean radiance, W/(m²·sr)
uniform vec3 u_eye;      // world units
uniform vec3 u_tint;
uniform uint u_own_object;  // the mirror being reflected in (0: none)

in vec3 v_position;
in vec3 v_normal;
flat in uint v_object_id;
flat in uint v_material;

layout(location = 0) out vec4 o_radiance;

void main() {
  GpuMaterial m = u_materials[v_material];
  int type = int(m.albedo_type.a + 0.5);
  if (type == DUO_MATERIAL_MIRROR && v_object_id == u_own_object) discard;
  vec3 p = v_position;
  vec3 wo = normalize(u_eye - p);
  vec3 n = v_normal;
  if (dot(n, n) < 1e-12) n = cross(dFdx(v_position), dFdy(v_position));
  n = normalize(n);
  if (dot(n, wo) < 0.0) n = -n;  // faces the eye, as the G-buffer's normal faces the camera
  vec3 radiance = m.emission.rgb;
  if (type == DUO_MATERIAL_MIRROR) radiance = mirror_ambient(m.albedo_type.rgb, environment_radiance(reflect(-wo, n)));
  if (type == DUO_MATERIAL_DIFFUSE) radiance = lambert_ambient(m.albedo_type.rgb, u_ambient);
  if (type == DUO_MATERIAL_PHONG) radiance = phong_ambient(m.albedo_type.rgb, m.specular.rgb, u_ambient);
  if (type == DUO_MATERIAL_DIFFUSE || type == DUO_MATERIAL_PHONG)
    for (int i = 0; i < u_light_count; ++i) {
      LightSample s = sample_light(u_lights[i], p);
      if (!light_reaches(n, s)) continue;
      radiance += type == DUO_MATERIAL_DIFFUSE ? lambert_direct(m.albedo_type.rgb, n, s, 1.0)
                                               : phong_direct(m.albedo_type.rgb, m.specular.rgb, m.specular.a, n, wo, s, 1.0);
    }
  o_radiance = vec4(u_tint * radiance, 1.0);
}
