<?xml version="1.0" encoding="utf-8"?>
<!-- Normal and bump maps on mesh spheres with vertex normals (tools/make_meshes.py):
     normalmap.png (raw) over an anisotropic rough copper, whose lobe turns with the tangent
     the normal map keeps, on uv-sphere.ply; the same normal map over a diffuse on
     sphere-nouv.ply, which has no texture coordinates (Mitsuba then maps each triangle by its
     barycentrics, its tangent the first edge); heightmap.png (raw) as a bump map over a
     diffuse on uv-sphere.ply and over an anisotropic rough aluminium on sphere-nouv.ply;
     under a rectangular area light and the sky of envmap-sphere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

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

    <texture type="bitmap" id="normals">
        <string name="filename" value="../textures/normalmap.png"/>
        <boolean name="raw" value="true"/>
    </texture>
    <texture type="bitmap" id="height">
        <string name="filename" value="../textures/heightmap.png"/>
        <boolean name="raw" value="true"/>
    </texture>

    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="-35"/><translate x="-1.1" y="0.6"/></transform>
        <bsdf type="normalmap">
            <ref id="normals" name="normalmap"/>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha_u" value="0.04"/><float name="alpha_v" value="0.35"/>
            </bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/sphere-nouv.ply"/>
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="40"/><translate x="0.2" y="0.6" z="-0.4"/></transform>
        <bsdf type="normalmap">
            <ref id="normals" name="normalmap"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.75, 0.6, 0.4"/></bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/uv-sphere.ply"/>
        <transform name="to_world"><scale value="0.55"/><rotate z="1" angle="30"/><translate x="1.35" y="0.55" z="0.2"/></transform>
        <bsdf type="bumpmap">
            <ref id="height"/>
            <float name="scale" value="0.1"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
        </bsdf>
    </shape>
    <shape type="ply">
        <string name="filename" value="../meshes/sphere-nouv.ply"/>
        <transform name="to_world"><scale value="0.4"/><rotate x="1" angle="-50"/><translate x="-0.3" y="0.4" z="1.3"/></transform>
        <bsdf type="bumpmap">
            <ref id="height"/>
            <float name="scale" value="0.05"/>
            <bsdf type="roughconductor">
                <string name="material" value="Al"/>
                <float name="alpha_u" value="0.05"/><float name="alpha_v" value="0.35"/>
            </bsdf>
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
