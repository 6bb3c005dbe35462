<?xml version="1.0" encoding="utf-8"?>
<!-- A floor, a rough metal sphere and a light, all 1e-4 units in size: offsets and epsilons must scale with the scene. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <!-- Mitsuba's default near_clip (0.01) would clip the whole scene. -->
        <float name="near_clip" value="1e-7"/>
        <transform name="to_world"><lookat origin="0, 0.0001, 0.0006" target="0, 0.00003, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="0.0002"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 0.00003, 0"/><float name="radius" value="0.00003"/>
        <bsdf type="roughconductor"><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="0.00004"/><rotate x="1" angle="90"/><translate y="0.0002"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
</scene>
