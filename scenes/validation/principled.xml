<?xml version="1.0" encoding="utf-8"?>
<!-- A grid of principled spheres, one feature each: a plastic-like dielectric, a rough gold-like
     metal, an anisotropic metal, a clearcoat over a rough blue base (top row); sheen on a rough
     base, rough glass (spec_trans 1), a checker-textured base_color, and a mix of every lobe
     (bottom row). Roughness varies from 0.3 to 0.9 between them. Same light setup as
     rough-conductors: a rectangular area light and a uniform environment. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="5"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.5, 9" target="0, 1.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="8"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1"/><rotate x="1" angle="60"/><translate y="5" z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>

    <shape type="sphere"><point name="center" value="-2.4, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.8, 0.2, 0.1"/><float name="roughness" value="0.3"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.9, 0.6, 0.3"/><float name="metallic" value="1"/>
            <float name="roughness" value="0.3"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.8"/><float name="metallic" value="1"/>
            <float name="roughness" value="0.5"/><float name="anisotropic" value="0.8"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.1, 0.2, 0.6"/><float name="roughness" value="0.7"/>
            <float name="clearcoat" value="1"/><float name="clearcoat_gloss" value="0.5"/></bsdf></shape>

    <shape type="sphere"><point name="center" value="-2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.6, 0.2, 0.4"/><float name="roughness" value="0.9"/>
            <float name="sheen" value="1"/><float name="sheen_tint" value="0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.9, 1, 0.9"/><float name="spec_trans" value="1"/>
            <float name="roughness" value="0.35"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled">
            <texture type="bitmap" name="base_color"><string name="filename" value="../textures/checker.png"/></texture>
            <float name="roughness" value="0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="principled"><rgb name="base_color" value="0.5, 0.7, 0.3"/><float name="roughness" value="0.4"/>
            <float name="metallic" value="0.3"/><float name="spec_trans" value="0.4"/><float name="spec_tint" value="0.5"/>
            <float name="anisotropic" value="0.5"/><float name="sheen" value="0.3"/><float name="flatness" value="0.5"/>
            <float name="clearcoat" value="0.5"/><float name="clearcoat_gloss" value="0.8"/></bsdf></shape>
</scene>
