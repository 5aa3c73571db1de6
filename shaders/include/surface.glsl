// Material inputs at one fragment: textures, factors, vertex colour and the
// normal-mapped shading normal.
#ifndef SURFACE_GLSL
#define SURFACE_GLSL

struct Surface {
    vec4 baseColor;
    float metallic;
    float roughness;
    float occlusion;
    vec3 emissive;
    vec3 geometricNormal;  // world space, facing the viewer's side for double-sided
    vec3 normal;           // world space, normal-mapped
};

// A tangent frame from screen-space derivatives for geometry without TANGENT:
// solves dp = T du + Bv dv over the pixel's neighbourhood. The bitangent keeps
// glTF's convention (B = w * cross(N, T), pointing toward -v, i.e. image "up").
mat3 derivativeTangentFrame(vec3 n, vec3 position, vec2 uv, out bool valid) {
    vec3 dpx = dFdx(position), dpy = dFdy(position);
    vec2 dux = dFdx(uv), duy = dFdy(uv);
    float det = dux.x * duy.y - duy.x * dux.y;
    vec3 t = (dpx * duy.y - dpy * dux.y);
    vec3 bv = (dpy * dux.x - dpx * duy.x);
    if (det < 0.0) { t = -t; bv = -bv; }
    t -= n * dot(n, t);
    valid = abs(det) > 1e-12 && dot(t, t) > 1e-20;
    if (!valid) return mat3(1.0);
    t = normalize(t);
    vec3 b = cross(n, t);
    float w = dot(b, bv) < 0.0 ? 1.0 : -1.0;
    return mat3(t, b * w, n);
}

Surface evaluateSurface(vec3 position, vec3 vertexNormal, vec4 tangent, vec2 uv0, vec2 uv1, vec4 color,
                        bool frontFacing) {
    Surface s;
    s.baseColor = material.baseColorFactor * color;
    if (hasTexture(TEX_BASE_COLOR))
        s.baseColor *= texture(baseColorTexture, textureUv(TEX_BASE_COLOR, material.texCoords.x, uv0, uv1));

    s.metallic = material.factors.x;
    s.roughness = material.factors.y;
    if (hasTexture(TEX_METALLIC_ROUGHNESS)) {
        vec4 mr = texture(metallicRoughnessTexture,
                          textureUv(TEX_METALLIC_ROUGHNESS, material.texCoords.y, uv0, uv1));
        s.roughness *= mr.g;
        s.metallic *= mr.b;
    }
    s.metallic = clamp(s.metallic, 0.0, 1.0);
    s.roughness = clamp(s.roughness, 0.03, 1.0);  // a perfect mirror's highlight has no area

    s.occlusion = 1.0;
    if (hasTexture(TEX_OCCLUSION)) {
        float ao = texture(occlusionTexture, textureUv(TEX_OCCLUSION, material.texCoords.w, uv0, uv1)).r;
        s.occlusion = 1.0 + material.factors.w * (ao - 1.0);
    }

    s.emissive = material.emissive.rgb;
    if (hasTexture(TEX_EMISSIVE))
        s.emissive *= texture(emissiveTexture, textureUv(TEX_EMISSIVE, material.texCoords2.x, uv0, uv1)).rgb;

    vec3 n = normalize(vertexNormal);
    bool flip = material.modes.y != 0 && !frontFacing;
    if (flip) n = -n;
    s.geometricNormal = n;
    s.normal = n;

    bool normalMaps = (frame.modes.w & FLAG_NORMAL_MAPS) != 0;
    if (normalMaps && hasTexture(TEX_NORMAL)) {
        vec2 uv = textureUv(TEX_NORMAL, material.texCoords.z, uv0, uv1);
        mat3 tbn;
        bool valid = true;
        if (tangent.w != 0.0 && dot(tangent.xyz, tangent.xyz) > 1e-20) {
            vec3 t = normalize(tangent.xyz - n * dot(n, tangent.xyz));
            float w = tangent.w < 0.0 ? -1.0 : 1.0;
            // The back of a double-sided surface sees the frame mirrored.
            tbn = mat3(t, cross(n, t) * (flip ? -w : w), n);
        } else {
            tbn = derivativeTangentFrame(n, position, uv, valid);
        }
        if (valid) {
            vec3 texel = texture(normalTexture, uv).xyz * 2.0 - 1.0;
            texel.xy *= material.factors.z;
            s.normal = normalize(tbn * texel);
        }
    }
    return s;
}

#endif
