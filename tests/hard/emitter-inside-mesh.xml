<?xml version="1.0" encoding="utf-8"?>
<!-- An emitting sphere inside a closed diffuse cube, seen from outside: no light escapes, so the image is black. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1, 6" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="cube"><transform name="to_world"><translate y="1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 1, 0"/><float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>
</scene>
