<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba's `ptracer` (light tracing, every vertex connected to the camera): a floor and two
     walls, a diffuse sphere, a rough glass sphere (light transported through it in importance
     mode, with its caustic) and a rough metal sphere, under a rectangular area light that the
     camera sees. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="5"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.2, 6.5" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><translate y="3" z="-2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.4"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate y="1" angle="90"/><translate x="-2.5" y="3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.8" y="0.5"/><rotate x="1" angle="90"/><translate x="0.3" y="3.2" z="0.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="12"/></emitter>
    </shape>

    <shape type="sphere"><point name="center" value="-1.2, 0.55, -0.4"/><float name="radius" value="0.55"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.3, 0.6, 0.6"/><float name="radius" value="0.6"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.5"/><float name="int_ior" value="1.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="1.6, 0.5, -0.6"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.25"/></bsdf></shape>
</scene>
