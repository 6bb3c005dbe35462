<?xml version="1.0" encoding="utf-8"?>
<!-- The camera inside a closed diffuse sphere that holds a light: every ray starts inside an object. -->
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
    <shape type="sphere"><point name="center" value="0, 1, 6"/><float name="radius" value="2"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 1, 5"/><float name="radius" value="0.2"/>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter></shape>
</scene>
