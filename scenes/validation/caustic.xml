<?xml version="1.0" encoding="utf-8"?>
<!-- A caustic: a smooth glass sphere focusing a sphere light onto a diffuse floor, plus a dim
     uniform environment. A path tracer finds the caustic only when a diffuse bounce from the
     floor happens to refract through the sphere into the light, so the light is the size that
     makes that reasonably likely: radius 0.5 (it was 0.15, with the same power, and its
     estimates were too noisy for the reference test's checks to have any power: s.e. 0.43% of
     the image at 1024 spp). The environment gives next-event estimation something for its MIS
     weight to matter on (the light alone is too small for BSDF sampling to find from the
     floor), and max_depth 4 ends at the shortest caustic path (camera, floor, two
     refractions, light), so one bounce less removes the caustic. -->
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
        <point name="center" value="0.6, 4, 0.2"/><float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="27"/></emitter>
    </shape>
</scene>
