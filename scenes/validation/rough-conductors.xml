<?xml version="1.0" encoding="utf-8"?>
<!-- A grid of rough conductor spheres: Beckmann (top row) and GGX (bottom row), gold, copper,
     aluminium and a white mirror, roughness growing to the right, one anisotropic; under a
     rectangular area light and a uniform environment (a small bright sun made
     the estimates too heavy-tailed for the statistical test at the test budget). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>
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
        <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.05"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Cu"/><float name="alpha" value="0.15"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Al"/><float name="alpha" value="0.3"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.4"/></bsdf></shape>

    <shape type="sphere"><point name="center" value="-2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Au"/><float name="alpha" value="0.05"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Cu"/><float name="alpha" value="0.15"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><string name="material" value="Al"/><float name="alpha" value="0.3"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha_u" value="0.4"/><float name="alpha_v" value="0.05"/></bsdf></shape>
</scene>
