<?xml version="1.0" encoding="utf-8"?>
<!-- A point light 1e-5 above a diffuse floor: the inverse-square singularity must stay finite. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 2" target="0, 0, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <emitter type="point"><point name="position" value="0.1, 0.00001, 0"/><rgb name="intensity" value="1"/></emitter>
</scene>
