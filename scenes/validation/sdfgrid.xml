<?xml version="1.0" encoding="utf-8"?>
<!-- The `sdfgrid` shape: a torus given as a 24^3 signed distance grid
     (scenes/volumes/torus-sdf.vol, made by tools/make_volumes.py) with its default smooth
     shading normals under a rough conductor, and a second one stretched along y with analytic
     normals, diffuse; a floor, a rectangular area light and a dim sky. No rotations: Mitsuba
     3.9 warns against them in to_world (radiant takes any affine map). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.2, 4.5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sdfgrid">
        <string name="filename" value="../volumes/torus-sdf.vol"/>
        <transform name="to_world"><translate x="-0.5" y="-0.5" z="-0.5"/>
            <scale value="2.2"/><translate x="-0.8" y="0.5"/></transform>
        <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.15"/></bsdf>
    </shape>
    <shape type="sdfgrid">
        <string name="filename" value="../volumes/torus-sdf.vol"/>
        <string name="normals" value="analytic"/>
        <transform name="to_world"><translate x="-0.5" y="-0.5" z="-0.5"/>
            <scale x="1.8" y="3" z="1.8"/><translate x="1.1" y="1"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.3, 0.2"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.5" y="1"/><rotate x="1" angle="60"/><translate y="3.5" z="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="7"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>
</scene>
