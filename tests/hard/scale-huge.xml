<?xml version="1.0" encoding="utf-8"?>
<!-- The scale-tiny scene at 1e6 units: the same image, far from unit scale the other way. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <!-- Mitsuba's default far_clip (1e4) would clip the whole scene. -->
        <float name="far_clip" value="1e8"/>
        <transform name="to_world"><lookat origin="0, 1000000, 6000000" target="0, 300000, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="2000000"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 300000, 0"/><float name="radius" value="300000"/>
        <bsdf type="roughconductor"><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="400000"/><rotate x="1" angle="90"/><translate y="2000000"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
</scene>
