<?xml version="1.0" encoding="utf-8"?>
<!-- principled with every parameter Mitsuba 3 lets be a texture given as one, on UV-mapped
     mesh spheres (scenes/meshes/uv-sphere.ply): metallic, anisotropic, clearcoat and sheen as
     checkerboards over a bitmap base colour with to_uv (the failing case of issue 21), and
     roughness, spec_trans, spec_tint, sheen_tint, flatness and clearcoat_gloss textured on a
     second; a normal map that is the identity as a rawconstant over a rough conductor, and a
     bump map through a bitmap with to_uv; under a rectangular area light and the sky of
     envmap-sphere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="5"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.4, 5" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.65"/><rotate x="1" angle="-30"/><translate x="-1.05" y="0.65"/></transform>
        <bsdf type="principled">
            <texture type="bitmap" name="base_color">
                <string name="filename" value="../textures/checker.png"/>
                <transform name="to_uv"><scale x="2" y="1"/><rotate z="1" angle="20"/></transform>
            </texture>
            <float name="roughness" value="0.3"/>
            <texture type="checkerboard" name="metallic">
                <float name="color0" value="0.9"/><float name="color1" value="0.1"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <texture type="checkerboard" name="anisotropic">
                <float name="color0" value="0.8"/><float name="color1" value="0"/>
                <transform name="to_uv"><scale x="6" y="3"/></transform>
            </texture>
            <texture type="checkerboard" name="clearcoat">
                <float name="color0" value="0"/><float name="color1" value="1"/>
                <transform name="to_uv"><scale x="3" y="5"/></transform>
            </texture>
            <texture type="checkerboard" name="sheen">
                <float name="color0" value="1"/><float name="color1" value="0.2"/>
                <transform name="to_uv"><scale x="5" y="4"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.55"/><rotate y="1" angle="50"/><translate x="0.3" y="0.55" z="-0.5"/></transform>
        <bsdf type="principled">
            <rgb name="base_color" value="0.3, 0.6, 0.8"/>
            <texture type="bitmap" name="roughness">
                <string name="filename" value="../textures/roughness-stripes.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <texture type="checkerboard" name="spec_trans">
                <float name="color0" value="0.9"/><float name="color1" value="0"/>
                <transform name="to_uv"><scale x="4" y="2"/></transform>
            </texture>
            <texture type="checkerboard" name="spec_tint">
                <float name="color0" value="0"/><float name="color1" value="1"/>
                <transform name="to_uv"><scale x="3" y="3"/></transform>
            </texture>
            <texture type="checkerboard" name="sheen_tint">
                <float name="color0" value="1"/><float name="color1" value="0"/>
                <transform name="to_uv"><scale x="5" y="2"/></transform>
            </texture>
            <float name="sheen" value="0.7"/>
            <texture type="checkerboard" name="flatness">
                <float name="color0" value="0.2"/><float name="color1" value="1"/>
                <transform name="to_uv"><scale x="2" y="4"/></transform>
            </texture>
            <float name="clearcoat" value="0.6"/>
            <texture type="checkerboard" name="clearcoat_gloss">
                <float name="color0" value="0.1"/><float name="color1" value="0.9"/>
                <transform name="to_uv"><scale x="6" y="2"/></transform>
            </texture>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.5"/><rotate z="1" angle="40"/><translate x="1.35" y="0.5" z="0.3"/></transform>
        <bsdf type="normalmap">
            <texture type="rawconstant" name="normalmap"><vector name="value" value="0.5, 0.5, 1"/></texture>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.3"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.4"/><translate x="-0.2" y="0.4" z="1.3"/></transform>
        <bsdf type="bumpmap">
            <texture type="bitmap">
                <string name="filename" value="../textures/heightmap.png"/>
                <boolean name="raw" value="true"/>
                <transform name="to_uv"><scale x="2" y="1"/><rotate z="1" angle="30"/></transform>
            </texture>
            <float name="scale" value="0.05"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.75, 0.3"/></bsdf>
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
