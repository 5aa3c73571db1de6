#version 460
#extension GL_GOOGLE_include_directive : require
#include "brdf.glsl"
#include "debug_views.glsl"
#include "environment.glsl"
#include "frame.glsl"
#include "lights.glsl"
#include "material.glsl"
#include "mesh_varyings.glsl"
#include "pipeline_constants.glsl"
#include "surface.glsl"
#include "tonemap.glsl"

layout(location = 0) out vec4 outColor;

// The interpolated frame, made orthonormal again (interpolation shortens and
// skews it), so that its transpose is its inverse.
mat3 tangentFrame() {
    vec3 n = normalize(vWorldNormal);
    vec3 t = vWorldTangent.xyz - n * dot(n, vWorldTangent.xyz);
    // A tangent interpolated into (near) the normal's direction leaves no
    // frame: any perpendicular keeps the shading finite there.
    vec3 anyPerpendicular = cross(n, abs(n.x) < 0.9 ? vec3(1.0, 0.0, 0.0) : vec3(0.0, 1.0, 0.0));
    t = normalize(dot(t, t) > 1e-12 ? t : anyPerpendicular);
    vec3 b = cross(n, t) * (vWorldTangent.w < 0.0 ? -1.0 : 1.0);
    return mat3(t, b, n);
}

vec3 towardLight(Light light) {
    return light.type == kLightDirectional ? -light.direction : light.position - vWorldPosition;
}

void main() {
    mat3 worldFrame = tangentFrame();
    mat3 toTangent = transpose(worldFrame);
    bool backFace = material.doubleSided != 0 && !gl_FrontFacing;
    Surface s = evaluateSurface(vUv.xy, vUv.zw, vColor, worldFrame, backFace);

    if (pipelineAlphaMode == kAlphaMask && s.baseColor.a < material.alphaCutoff) discard;
    float alpha = pipelineAlphaMode == kAlphaBlend ? clamp(s.baseColor.a, 0.0, 1.0) : 1.0;

    if (pipelineUnlit != 0 && pipelineDebugView == kDebugNone) {
        // KHR_materials_unlit: the base colour, lit by nothing.
        outColor = vec4(displayTransform(s.baseColor.rgb, frame.exposure, pipelineTonemap), alpha);
        return;
    }

    SurfacePoint sp;
    vec3 dielectricBase = s.baseColor.rgb * (1.0 - s.metallic);
    sp.diffuseColor = dielectricBase * (1.0 - s.transmission);
    sp.baseColor = s.baseColor.rgb;
    sp.metallic = s.metallic;
    sp.dielectricF0 = s.dielectricF0;
    sp.specularWeight = s.specularWeight;
    // Schlick's Fresnel is linear in f0: the mix of the lobes' f0 is the mix of theirs.
    sp.f0 = mix(s.dielectricF0 * s.specularWeight, s.baseColor.rgb, s.metallic);
    sp.roughness = s.roughness;
    sp.alpha = s.roughness * s.roughness;

    // Punctual lights, in the tangent frame.
    vec3 n = s.tangentNormal;
    vec3 toEye = frame.perspective != 0 ? frame.eye - vWorldPosition : -frame.forward;
    vec3 v = normalize(toTangent * toEye);
    vec3 color = vec3(0.0);
    vec3 lambert = vec3(0.0);  // the diffuse term alone, for its debug view
    for (int i = 0; i < frame.lightCount; ++i) {
        vec3 l = normalize(toTangent * towardLight(frame.lights[i]));
        vec3 radiance = incidentRadiance(frame.lights[i], vWorldPosition);
        color += shadePunctual(sp, n, v, l, radiance);
        if (pipelineDebugView == kDebugDiffuse) lambert += sp.diffuseColor / PI * radiance * max(dot(n, l), 0.0);
    }

    // Environment light, looked up in world space: its irradiance for
    // diffuse; for specular, the environment along the reflected ray, from a
    // blurrier mip level the rougher the surface.
    vec3 nWorld = s.normal;
    vec3 vWorld = worldFrame * v;  // v is in the front frame's coordinates
    float nDotV = clamp(dot(n, v), 1e-4, 1.0);
    vec3 r = reflect(-vWorld, nWorld);
    vec3 specularLight = environmentRadiance(lookupDirection(vWorldPosition, r), s.roughness);
    vec2 brdf = environmentBrdf(nDotV, s.roughness);
    float f90 = mix(sp.specularWeight, 1.0, sp.metallic);  // the dielectric's grazing reflection is weighted too
    vec3 reflected = sp.f0 * brdf.x + brdf.y * f90;
    // The dielectric's diffuse and transmitted light is what its specular
    // lobe does not reflect (KHR_materials_specular's mix).
    float unreflected = 1.0 - sp.specularWeight * maxComponent(s.dielectricF0 * brdf.x + brdf.y);
    vec3 ambient = sp.diffuseColor * unreflected * irradiance(nWorld) + specularLight * reflected;
    if (s.transmission > 0.0) {
        // A thin wall lets through, straight along the view ray: the
        // environment behind it, or the live scene behind it through its
        // probe. A body (KHR_materials_volume) refracts the ray as it enters
        // and absorbs along its thickness.
        vec3 through = -vWorld;
        vec3 absorbed = vec3(1.0);
        if (material.thickness > 0.0) {
            // An infinite ior (0) bends the ray as far as it goes: along -n.
            vec3 refracted = material.ior == 0.0 ? -nWorld : refract(-vWorld, nWorld, 1.0 / max(material.ior, 1.0));
            through = dot(refracted, refracted) > 0.0 ? refracted : through;
            // pow(0, 0) is undefined: no thickness absorbs nothing.
            absorbed = s.thickness > 0.0 ? pow(material.attenuationPerUnit, vec3(s.thickness)) : vec3(1.0);
        }
        vec3 behind = environmentRadiance(lookupDirection(vWorldPosition, through), s.roughness) * absorbed;
        ambient += dielectricBase * s.transmission * unreflected * behind;
    }
    color += ambient * s.occlusion;
    color += s.emissive;

    if (s.clearcoat > 0.0) {
        // KHR_materials_clearcoat: the layer reflects F_coat of what reaches
        // it, everything beneath (emission too) is seen through 1 - clearcoat *
        // F_coat, with the layer's Fresnel at its normal and the view.
        vec3 nc = s.clearcoatNormal;
        float ncDotV = clamp(dot(nc, vWorld), 1e-4, 1.0);
        float coatAlpha = s.clearcoatRoughness * s.clearcoatRoughness;
        vec3 coat = vec3(0.0);
        for (int i = 0; i < frame.lightCount; ++i)
            coat += shadeClearcoat(nc, vWorld, normalize(towardLight(frame.lights[i])), coatAlpha,
                                   incidentRadiance(frame.lights[i], vWorldPosition));
        vec2 coatBrdf = environmentBrdf(ncDotV, s.clearcoatRoughness);
        coat += environmentRadiance(lookupDirection(vWorldPosition, reflect(-vWorld, nc)), s.clearcoatRoughness) *
                (0.04 * coatBrdf.x + coatBrdf.y) * s.occlusion;
        float coatFresnel = fresnelSchlick(vec3(0.04), ncDotV).x;
        color = color * (1.0 - s.clearcoat * coatFresnel) + s.clearcoat * coat;
    }

    if (pipelineDebugView != kDebugNone) {
        vec3 firstLight = frame.lightCount > 0 ? normalize(toTangent * towardLight(frame.lights[0])) : vec3(0.0);
        vec3 debug = pipelineDebugView == kDebugReflection
                         ? displayTransform(specularLight, frame.exposure, pipelineTonemap)
                         : debugColor(pipelineDebugView, s, vUv.xy, firstLight, lambert);
        outColor = vec4(debug, 1.0);
        return;
    }
    outColor = vec4(displayTransform(color, frame.exposure, pipelineTonemap), alpha);
}
