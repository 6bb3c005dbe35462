<?xml version="1.0" encoding="utf-8"?>
<!-- Looking into a glass cube at a grazing angle: most paths inside are totally internally reflected many times. The cube floats 0.2 above the floor: a face on the floor would be coplanar with it, and which surface a ray meets there is up to each renderer. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="3, 1.1, 3" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="cube"><transform name="to_world"><rotate y="1" angle="30"/><translate y="1.2"/></transform>
        <bsdf type="dielectric"><float name="int_ior" value="2.4"/></bsdf></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf></shape>
    <emitter type="constant"><rgb name="radiance" value="1"/></emitter>
</scene>
