<?xml version="1.0" encoding="utf-8"?>
<!-- The caustic scene (caustic.xml) with its sphere light at radius 0.15 instead of 0.5 and
     the same power (radiance 27 * (0.5 / 0.15)^2 = 300): a path tracer now finds the caustic
     only when a diffuse bounce from the floor refracts through the glass into a light of a
     tenth of the solid angle, while photons leave the light whatever its size. Only
     `radiant converge` uses it (!speed-only): the time SPPM and path tracing take to reach
     the same relMSE. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0, 3.5, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 1, 0"/><float name="radius" value="0.6"/>
        <bsdf type="dielectric"/>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
    <shape type="sphere">
        <point name="center" value="0.6, 4, 0.2"/><float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="300"/></emitter>
    </shape>
</scene>
