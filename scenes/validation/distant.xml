<?xml version="1.0" encoding="utf-8"?>
<!-- The `distant` sensor: the radiance leaving the scene along one direction, averaged over a
     target disk on the sphere's side (a nested shape, not part of the scene), in the
     radiancemeter scene's geometry (a 1x1 film). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="max_depth" value="3"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="distant">
        <vector name="direction" value="-0.3, -0.5, -1"/>
        <shape type="disk" name="target">
            <transform name="to_world"><scale value="0.6"/><translate y="0.8" z="0.9"/></transform>
        </shape>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="1"/><integer name="height" value="1"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" value="0, 0.8, 0"/><float name="radius" value="0.8"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="60"/><translate x="1" y="2.5" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7, 6"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
</scene>
