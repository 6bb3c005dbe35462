<?xml version="1.0" encoding="utf-8"?>
<!-- Rough conductor, dielectric and plastic spheres at alpha 1e-4 and 1 (GGX and Beckmann defaults), under a small light and a sky. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.5, 7" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="sphere"><point name="center" value="-2.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><float name="alpha" value="0.0001"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-1.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughconductor"><float name="alpha" value="1"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.0001"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughdielectric"><float name="alpha" value="1"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="1.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.0001"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.5, 1, 0"/><float name="radius" value="0.45"/>
        <bsdf type="roughplastic"><float name="alpha" value="1"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 4, 2"/><float name="radius" value="0.1"/>
        <emitter type="area"><rgb name="radiance" value="100"/></emitter></shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
</scene>
