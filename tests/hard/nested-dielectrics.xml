<?xml version="1.0" encoding="utf-8"?>
<!-- A thin glass slab (1e-3 thick) and a glass sphere inside a water sphere (interfaces with both indices given), lit by an area light. -->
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
    <shape type="cube"><transform name="to_world"><scale x="1" y="1" z="0.0005"/><translate x="-1.2" y="1"/></transform>
        <bsdf type="dielectric"/></shape>
    <shape type="sphere"><point name="center" value="0.8, 1, 0"/><float name="radius" value="0.8"/>
        <bsdf type="dielectric"><string name="int_ior" value="water"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 1, 0"/><float name="radius" value="0.4"/>
        <bsdf type="dielectric"><string name="int_ior" value="bk7"/><string name="ext_ior" value="water"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="1"/><rotate x="1" angle="90"/><translate y="4"/></transform>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter></shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>
</scene>
