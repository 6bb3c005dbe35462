<?xml version="1.0" encoding="utf-8"?>
<!-- Rough glass: a grid of roughdielectric spheres, Beckmann (top row) and GGX (bottom row),
     roughness growing to the right from 0.05, with one anisotropic sphere and one whose
     roughness is a bitmap (stripes of alpha 0.05 and 0.3), and two thindielectric panes (one
     tinted, one of water's index) standing between them; over a checkered floor, under a
     rectangular area light and a uniform environment. The panes' transmission is a null
     lobe, as in Mitsuba 3, whose hide_emitters keeps the environment hidden behind them. -->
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
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.5, 9" target="0, 1.1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="bitmap" name="reflectance">
                <string name="filename" value="../textures/checker.png"/>
                <string name="filter_type" value="nearest"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1"/><rotate x="1" angle="60"/><translate y="5" z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>

    <shape type="sphere"><point name="center" value="-2.4, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.05"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.15"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><float name="alpha" value="0.4"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 2.1, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/></bsdf></shape>

    <shape type="sphere"><point name="center" value="-2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.05"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.15"/>
            <rgb name="specular_transmittance" value="0.9, 0.75, 0.5"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/><float name="alpha" value="0.4"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughdielectric">
            <texture type="bitmap" name="alpha">
                <string name="filename" value="../textures/roughness-stripes.png"/>
                <boolean name="raw" value="true"/>
            </texture>
        </bsdf></shape>

    <shape type="rectangle">
        <transform name="to_world"><scale x="0.35" y="0.8"/><rotate y="1" angle="30"/><translate x="-1.6" y="0.8" z="1"/></transform>
        <bsdf type="thindielectric"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.35" y="0.8"/><rotate y="1" angle="-30"/><translate x="1.6" y="0.8" z="1"/></transform>
        <bsdf type="thindielectric">
            <string name="int_ior" value="water"/>
            <rgb name="specular_transmittance" value="0.6, 0.8, 1"/>
        </bsdf>
    </shape>
</scene>
