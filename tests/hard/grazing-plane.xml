<?xml version="1.0" encoding="utf-8"?>
<!-- A ground plane 1e5 units across seen at a grazing angle from 2e-3 above it, with a sphere of radius 1e-3 on it and a sun and sky: self-intersection and precision far from the origin. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="60"/>
        <float name="near_clip" value="1e-5"/>
        <float name="far_clip" value="1e6"/>
        <transform name="to_world"><lookat origin="0, 0.002, 0.02" target="0, 0.001, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="100000"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 0.001, 0"/><float name="radius" value="0.001"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf></shape>
    <emitter type="directional"><vector name="direction" value="1, -0.2, 0.3"/><rgb name="irradiance" value="3"/></emitter>
    <emitter type="constant"><rgb name="radiance" value="0.3, 0.4, 0.5"/></emitter>
</scene>
