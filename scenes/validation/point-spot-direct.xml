<?xml version="1.0" encoding="utf-8"?>
<!-- point-spot.xml's delta lights (a point light and a spot light with its falloff on the
     floor) rendered by the `direct` integrator: emitter samples only reach delta lights. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="direct">
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 3, 6" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="grey"><rgb name="reflectance" value="0.6"/></bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
        <ref id="grey"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><translate y="2" z="-3"/></transform>
        <ref id="grey"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="-1.2, 0.7, 0"/><float name="radius" value="0.7"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2, 0.4, 0.8"/></bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.2, 0.5, 0.5"/><float name="radius" value="0.5"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.3, 0.2"/></bsdf>
    </shape>
    <emitter type="point">
        <point name="position" value="-2, 3, 2"/>
        <rgb name="intensity" value="12, 11, 10"/>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="2, 4, 1" target="0.5, 0, -0.5" up="0, 1, 0"/></transform>
        <rgb name="intensity" value="40, 35, 25"/>
        <float name="cutoff_angle" value="30"/>
        <float name="beam_width" value="20"/>
    </emitter>
</scene>
