<?xml version="1.0" encoding="utf-8"?>
<!-- principledthin (Mitsuba 3's thin principled BSDF): leaves and panes lit from both sides.
     A rough translucent pane (spec_trans, eta), a diffuse-transmitting leaf (diff_trans, sheen,
     flatness) with a checkerboard base colour, a pane mixing every lobe with textured roughness
     and eta, and a UV-mapped mesh sphere with anisotropic, tinted specular transmission; in
     front of a bright panel, under a rectangular area light and the sky of envmap-sphere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="5"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.4, 5" target="0, 0.8, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale x="0.6" y="0.7"/><rotate y="1" angle="25"/><translate x="-1.2" y="0.9"/></transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.9, 0.85, 0.7"/>
            <float name="roughness" value="0.35"/>
            <float name="spec_trans" value="0.85"/>
            <float name="eta" value="1.45"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.55" y="0.7"/><rotate y="1" angle="-15"/><translate x="0.05" y="0.9" z="-0.3"/></transform>
        <bsdf type="principledthin">
            <texture type="checkerboard" name="base_color">
                <rgb name="color0" value="0.3, 0.7, 0.2"/><rgb name="color1" value="0.7, 0.6, 0.1"/>
                <transform name="to_uv"><scale x="4" y="5"/></transform>
            </texture>
            <float name="roughness" value="0.6"/>
            <float name="diff_trans" value="1.3"/>
            <float name="sheen" value="0.7"/>
            <float name="sheen_tint" value="0.5"/>
            <float name="flatness" value="0.6"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.6"/><rotate y="1" angle="-35"/><translate x="1.25" y="0.8" z="0.2"/></transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.4, 0.6, 0.9"/>
            <texture type="bitmap" name="roughness">
                <string name="filename" value="../textures/roughness-stripes.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <texture type="checkerboard" name="eta">
                <float name="color0" value="1.2"/><float name="color1" value="1.7"/>
                <transform name="to_uv"><scale x="3" y="3"/></transform>
            </texture>
            <float name="spec_trans" value="0.5"/>
            <float name="diff_trans" value="0.8"/>
            <float name="spec_tint" value="0.6"/>
            <float name="sheen" value="0.4"/>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-40"/><translate x="-0.2" y="0.4" z="1.2"/></transform>
        <bsdf type="principledthin">
            <rgb name="base_color" value="0.95, 0.6, 0.4"/>
            <float name="roughness" value="0.4"/>
            <float name="anisotropic" value="0.8"/>
            <float name="spec_trans" value="0.7"/>
            <float name="spec_tint" value="0.4"/>
            <float name="eta" value="1.5"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.4, 0.45"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2.5" y="1"/><translate y="1" z="-2"/></transform>
        <emitter type="area"><rgb name="radiance" value="1.5, 1.5, 1.4"/></emitter>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.4"/><rotate x="1" angle="120"/><translate x="-1" y="3" z="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7.5, 7"/></emitter>
    </shape>
    <emitter type="envmap"><string name="filename" value="../textures/sky.exr"/></emitter>
</scene>
