<?xml version="1.0" encoding="utf-8"?>
<!-- A grid of plastic spheres: smooth `plastic` (top row: two colours, one nonlinear, one
     textured with the checker, one of IOR 1.9), rough `roughplastic` with Beckmann (middle row)
     and GGX (bottom row) coatings, roughness growing to the right from 0.05 to 0.4, one
     nonlinear and one textured per row; under a rectangular area light and a uniform
     environment, as in rough-conductors.xml. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>
    <default name="hide_emitters" value="true"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.4, 9" target="0, 1.75, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <texture type="bitmap" id="checker">
        <string name="filename" value="../textures/checker.png"/>
    </texture>

    <shape type="rectangle">
        <transform name="to_world"><scale value="8"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1"/><rotate x="1" angle="60"/><translate y="6" z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>

    <shape type="sphere"><point name="center" value="-2.4, 3.0, 0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.7, 0.15, 0.1"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 3.0, 0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.1, 0.3, 0.8"/>
            <boolean name="nonlinear" value="true"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 3.0, 0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><ref name="diffuse_reflectance" id="checker"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 3.0, 0"/><float name="radius" value="0.5"/>
        <bsdf type="plastic"><rgb name="diffuse_reflectance" value="0.8, 0.75, 0.2"/>
            <float name="int_ior" value="1.9"/></bsdf></shape>

    <shape type="sphere"><point name="center" value="-2.4, 1.8, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.05"/>
            <rgb name="diffuse_reflectance" value="0.2, 0.6, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 1.8, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.1"/>
            <rgb name="diffuse_reflectance" value="0.8, 0.3, 0.5"/><boolean name="nonlinear" value="true"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 1.8, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.2"/>
            <ref name="diffuse_reflectance" id="checker"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 1.8, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><float name="alpha" value="0.4"/>
            <rgb name="diffuse_reflectance" value="0.6, 0.6, 0.6"/></bsdf></shape>

    <shape type="sphere"><point name="center" value="-2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.05"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.1, 0.1"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="-0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.1"/>
            <ref name="diffuse_reflectance" id="checker"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0.8, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.2"/>
            <rgb name="diffuse_reflectance" value="0.9, 0.5, 0.1"/><boolean name="nonlinear" value="true"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="2.4, 0.6, 0"/><float name="radius" value="0.5"/>
        <bsdf type="roughplastic"><string name="distribution" value="ggx"/><float name="alpha" value="0.4"/>
            <rgb name="diffuse_reflectance" value="0.3, 0.5, 0.7"/><float name="int_ior" value="1.6"/></bsdf></shape>
</scene>
