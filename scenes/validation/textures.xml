<?xml version="1.0" encoding="utf-8"?>
<!-- Procedural and mesh textures: a checkerboard floor (to_uv scaled and translated) and two
     panels of the same PLY grid (scenes/meshes/attribute-grid.ply, from tools/make_meshes.py)
     coloured by its interpolated vertex colours and by its per-face colours through
     mesh_attribute, under a rectangular area light and a dim uniform environment. -->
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
        <transform name="to_world"><lookat origin="0, 1.6, 5" target="0, 0.75, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="rectangle">
        <transform name="to_world"><scale value="3"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <texture type="checkerboard" name="reflectance">
                <rgb name="color0" value="0.8, 0.35, 0.2"/>
                <rgb name="color1" value="0.15, 0.3, 0.7"/>
                <transform name="to_uv"><scale x="5" y="4"/><translate x="0.3"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/attribute-grid.ply"/>
        <transform name="to_world"><scale value="0.7"/><rotate y="1" angle="20"/><translate x="-0.85" y="0.8" z="0"/></transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance">
                <string name="name" value="vertex_color"/><float name="scale" value="0.9"/>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/attribute-grid.ply"/>
        <transform name="to_world"><scale value="0.7"/><rotate y="1" angle="-20"/><translate x="0.85" y="0.8" z="0"/></transform>
        <bsdf type="diffuse">
            <texture type="mesh_attribute" name="reflectance"><string name="name" value="face_color"/></texture>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="0.8"/><rotate x="1" angle="130"/><translate y="3.2" z="2.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="6, 5.6, 5"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15, 0.17, 0.2"/></emitter>
</scene>
