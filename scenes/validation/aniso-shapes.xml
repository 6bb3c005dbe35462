<?xml version="1.0" encoding="utf-8"?>
<!-- Anisotropic roughness on the analytic shapes, each with its own parametrisation as in
     Mitsuba 3 (dp/du along the azimuth of a sphere and a cylinder, radial on a disk, along x
     on a rectangle): GGX rough conductors with alpha_u != alpha_v on a sphere and a cylinder
     turned off their default axes, on a disk, and through a normal map on a rectangle turned
     about its normal; under a rectangular area light and the sky of envmap-sphere. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.6, 5" target="0, 0.6, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="roughconductor" id="ggx">
        <string name="material" value="Au"/>
        <string name="distribution" value="ggx"/>
        <float name="alpha_u" value="0.04"/><float name="alpha_v" value="0.4"/>
    </bsdf>

    <shape type="sphere">
        <transform name="to_world"><scale value="0.6"/><rotate x="1" angle="-60"/><rotate y="1" angle="30"/><translate x="-1.1" y="0.6"/></transform>
        <ref id="ggx"/>
    </shape>
    <shape type="cylinder">
        <float name="radius" value="0.35"/>
        <transform name="to_world"><rotate y="1" angle="70"/><rotate x="1" angle="20"/><translate x="0.1" y="0.4" z="-0.5"/></transform>
        <ref id="ggx"/>
    </shape>
    <shape type="disk">
        <transform name="to_world"><scale value="0.55"/><rotate x="1" angle="-55"/><translate x="1.2" y="0.7" z="0.3"/></transform>
        <ref id="ggx"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.35"/><rotate z="1" angle="35"/><rotate x="1" angle="-70"/><translate x="-0.2" y="0.2" z="1.2"/></transform>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="../textures/normalmap.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <bsdf type="roughconductor">
                <string name="material" value="Cu"/>
                <float name="alpha_u" value="0.3"/><float name="alpha_v" value="0.04"/>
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
