<?xml version="1.0" encoding="utf-8"?>
<!-- The `directionalarea` emitter: a tilted rectangle sends a beam of parallel light along its
     normal onto a floor, a wall and a diffuse sphere, with sharp-edged shadows, plus a dim
     diffuse area light. Only light tracing sees a directional area light (Mitsuba's path
     tracer renders it black), so the scene renders with `ptracer`. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="ptracer">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.5, 6" target="0, 0.8, 0" up="0, 1, 0"/></transform>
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
        <transform name="to_world"><scale value="3"/><translate z="-2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5, 0.6, 0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.7, 0"/><float name="radius" value="0.7"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.4, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.8"/><rotate x="1" angle="120"/><rotate y="1" angle="-15"/><translate x="0.2" y="4" z="2.2"/></transform>
        <emitter type="directionalarea"><rgb name="radiance" value="3, 2.8, 2.5"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="90"/><translate x="-1.5" y="3" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="1.5"/></emitter>
    </shape>
</scene>
