<?xml version="1.0" encoding="utf-8"?>
<!-- Veach's multiple importance sampling scene: four rough metal plates, from nearly smooth to
     rough, reflecting four sphere lights of decreasing size and increasing radiance (equal
     power), in front of a dark diffuse wall. Each plate/light pair favours a different
     sampling strategy. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="2"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="35"/>
        <transform name="to_world"><lookat origin="0, 2, 15" target="0, -2, 2.5" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="10"/><translate y="0" z="-2"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="10"/><rotate x="1" angle="-90"/><translate y="-4"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.2"/></bsdf>
    </shape>

    <!-- Plates tilted so that each reflects the row of lights towards the camera. -->
    <shape type="rectangle">
        <transform name="to_world"><scale x="4" y="0.45"/><rotate x="1" angle="-61"/><translate y="-3.4" z="0.7"/></transform>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.005"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="4" y="0.45"/><rotate x="1" angle="-71"/><translate y="-2.6" z="1.7"/></transform>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.02"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="4" y="0.45"/><rotate x="1" angle="-82"/><translate y="-1.8" z="2.7"/></transform>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.05"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="4" y="0.45"/><rotate x="1" angle="-90"/><translate y="-1.0" z="3.7"/></transform>
        <bsdf type="roughconductor"><string name="distribution" value="ggx"/><float name="alpha" value="0.15"/></bsdf>
    </shape>

    <shape type="sphere"><point name="center" value="-3, 0, 0"/><float name="radius" value="0.03"/>
        <emitter type="area"><rgb name="radiance" value="800"/></emitter></shape>
    <shape type="sphere"><point name="center" value="-1, 0, 0"/><float name="radius" value="0.1"/>
        <emitter type="area"><rgb name="radiance" value="72"/></emitter></shape>
    <shape type="sphere"><point name="center" value="1, 0, 0"/><float name="radius" value="0.3"/>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>
    <shape type="sphere"><point name="center" value="3, 0, 0"/><float name="radius" value="0.9"/>
        <emitter type="area"><rgb name="radiance" value="0.9"/></emitter></shape>
    <emitter type="constant"><rgb name="radiance" value="0.02"/></emitter>
</scene>
