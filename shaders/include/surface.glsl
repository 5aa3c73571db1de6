// Material inputs at one fragment: textures, factors, vertex colour, and the
// shading normal in the tangent frame and in world space.
#ifndef SURFACE_GLSL
#define SURFACE_GLSL

struct Surface {
    vec4 baseColor;
    float metallic;
    float roughness;
    float occlusion;
    vec3 emissive;
    vec3 normalTexel;     // the normal map's texel as stored (0..1), or flat
    vec3 tangentNormal;   // the shading normal in the tangent frame
    mat3 worldFrame;      // tangent, bitangent, geometric normal in world space, turned to the viewer's side
    vec3 normal;          // the shading normal in world space
};

Surface evaluateSurface(vec2 uv0, vec2 uv1, vec4 color, mat3 worldFrame, bool backFace) {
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

    // glTF normal maps: +X toward +u, +Y toward the image's top (the
    // bitangent), scaled in X and Y by normalTexture.scale.
    s.normalTexel = vec3(0.5, 0.5, 1.0);
    vec3 n = vec3(0.0, 0.0, 1.0);
    bool normalMaps = (frame.modes.w & FLAG_NORMAL_MAPS) != 0;
    if (normalMaps && hasTexture(TEX_NORMAL)) {
        s.normalTexel = texture(normalTexture, textureUv(TEX_NORMAL, material.texCoords.z, uv0, uv1)).xyz;
        n = s.normalTexel * 2.0 - 1.0;
        n.xy *= material.factors.z;
        n = dot(n, n) > 1e-12 ? normalize(n) : vec3(0.0, 0.0, 1.0);
    }
    // The back of a double-sided surface is the same surface turned round:
    // its whole frame reverses, which in the front frame's coordinates (those
    // of the interpolated light and view vectors) negates the normal.
    if (backFace) n = -n;
    s.tangentNormal = n;
    s.normal = normalize(worldFrame * n);
    s.worldFrame = backFace ? -worldFrame : worldFrame;
    return s;
}

#endif
