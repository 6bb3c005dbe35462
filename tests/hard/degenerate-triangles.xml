<?xml version="1.0" encoding="utf-8"?>
<!-- A mesh of slivers (aspect 1e6), repeated vertices and collinear triangles, as a light and as a lit surface. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1, 4" target="0, 0.7, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="obj"><string name="filename" value="meshes/slivers.obj"/>
        <bsdf type="diffuse"/></shape>
    <shape type="obj"><string name="filename" value="meshes/slivers.obj"/><transform name="to_world"><translate y="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="2"/></emitter></shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
</scene>
