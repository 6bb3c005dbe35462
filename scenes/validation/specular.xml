<?xml version="1.0" encoding="utf-8"?>
<!-- Mirror, gold and glass spheres (smooth conductor and dielectric) on a diffuse floor, under a
     large area light and a dim uniform environment. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="8"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.2, 6" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../textures/checker.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="-1.6, 0.7, 0"/><float name="radius" value="0.7"/>
        <bsdf type="conductor"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="0, 0.7, 0.3"/><float name="radius" value="0.7"/>
        <bsdf type="dielectric"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.6, 0.7, 0"/><float name="radius" value="0.7"/>
        <bsdf type="conductor"><string name="material" value="Au"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2.5" y="1.5"/><rotate x="1" angle="90"/><translate y="4" z="0.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="4, 3.8, 3.5"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15, 0.18, 0.25"/></emitter>
</scene>
