<?xml version="1.0" encoding="utf-8"?>
<!-- Anisotropic roughness on a UV-mapped mesh sphere (scenes/meshes/uv-sphere.ply, from
     tools/make_meshes.py, with vertex normals): a Beckmann rough conductor whose alpha_u and
     alpha_v are two different checkerboards, so the image depends on dp/du of every triangle
     and on the shading frame built from it; beside it the same material on a second mesh
     sphere turned about its axis, and a rough dielectric with anisotropic GGX roughness on a
     third without texture coordinates (sphere-nouv.ply: Mitsuba's tangent is then each
     triangle's first edge), under the sky of envmap-sphere and a rectangular area light. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="38"/>
        <transform name="to_world"><lookat origin="0, 1.2, 5" target="0, 0.55, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="roughconductor" id="aniso">
        <string name="material" value="Au"/>
        <string name="distribution" value="beckmann"/>
        <texture type="checkerboard" name="alpha_u">
            <float name="color0" value="0.03"/><float name="color1" value="0.4"/>
            <transform name="to_uv"><scale x="6" y="3"/></transform>
        </texture>
        <texture type="checkerboard" name="alpha_v">
            <float name="color0" value="0.25"/><float name="color1" value="0.05"/>
            <transform name="to_uv"><scale x="4" y="2"/></transform>
        </texture>
    </bsdf>

    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.75"/><rotate x="1" angle="20"/><translate x="-0.8" y="0.75"/></transform>
        <ref id="aniso"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.55"/><rotate z="1" angle="70"/><rotate y="1" angle="35"/><translate x="0.95" y="0.55" z="0.3"/></transform>
        <ref id="aniso"/>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/sphere-nouv.ply"/>
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-30"/><translate x="0.2" y="0.4" z="1.4"/></transform>
        <bsdf type="roughdielectric">
            <string name="distribution" value="ggx"/>
            <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.45"/>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.4, 0.4, 0.45"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.4"/><rotate x="1" angle="120"/><translate x="-1" y="3" z="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7.5, 7"/></emitter>
    </shape>
    <emitter type="envmap"><string name="filename" value="../textures/sky.exr"/></emitter>
</scene>
