<?xml version="1.0" encoding="utf-8"?>
<!-- A 20-triangle icosahedron with its vertex normals (shading normals up to 37 degrees from the faces), in glass, metal and diffuse: shading and geometric normals disagree on the side of the surface. -->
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
    <shape type="obj"><string name="filename" value="meshes/icosahedron.obj"/><transform name="to_world"><translate x="-1.6" y="1"/></transform>
        <bsdf type="dielectric"/></shape>
    <shape type="obj"><string name="filename" value="meshes/icosahedron.obj"/><transform name="to_world"><translate y="1"/></transform>
        <bsdf type="roughconductor"><float name="alpha" value="0.05"/></bsdf></shape>
    <shape type="obj"><string name="filename" value="meshes/icosahedron.obj"/><transform name="to_world"><translate x="1.6" y="1"/></transform>
        <bsdf type="diffuse"/></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <emitter type="directional"><vector name="direction" value="0.3, -1, -0.5"/><rgb name="irradiance" value="2"/></emitter>
    <emitter type="constant"><rgb name="radiance" value="0.3"/></emitter>
</scene>
