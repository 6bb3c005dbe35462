<?xml version="1.0" encoding="utf-8"?>
<!-- A closed room lit only indirectly: the light sits behind a partition wall, facing up, so
     the camera's side is lit by light bounced off the ceiling. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="6"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="60"/>
        <transform name="to_world"><lookat origin="0, 1.2, 2.7" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="wall"><rgb name="reflectance" value="0.75, 0.72, 0.68"/></bsdf>
    <!-- The room: [-2, 2] x [0, 2.5] x [-3, 3], walls facing inwards. -->
    <shape type="cube">
        <transform name="to_world"><scale x="2" y="1.25" z="3"/><translate y="1.25"/></transform>
        <boolean name="flip_normals" value="true"/>
        <ref id="wall"/>
    </shape>
    <!-- The partition across the room at z = -1, open above y = 2. -->
    <shape type="cube">
        <transform name="to_world"><scale x="2" y="1" z="0.05"/><translate y="1" z="-1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.5, 0.7"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="-90"/><translate y="0.3" z="-2"/></transform>
        <emitter type="area"><rgb name="radiance" value="30, 28, 24"/></emitter>
    </shape>
</scene>
