<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba-compatibility emitters: a `projector` casting slide.png (16x8, so its aspect ratio
     sets the frustum) onto the back wall past a sphere, a `spot` projecting the same slide onto
     the floor (Mitsuba mirrors one against the other), and an `area` light with textured
     radiance (glow.exr, values up to 6) seen directly. No textured sphere light: Mitsuba
     3.6.4's emitter sampling of one is biased (docs/validation.md). Textures:
     tools/make_textures.py. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="45"/>
        <transform name="to_world"><lookat origin="0, 2.2, 6" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <bsdf type="diffuse" id="white"><rgb name="reflectance" value="0.7"/></bsdf>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><rotate x="1" angle="-90"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="5"/><translate z="-2"/></transform>
        <ref id="white"/>
    </shape>
    <shape type="sphere">
        <point name="center" value="-0.3, 0.6, 0"/><float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.6, 0.55, 0.5"/></bsdf>
    </shape>

    <emitter type="projector">
        <transform name="to_world"><lookat origin="-1.5, 2.0, 3.0" target="0.3, 1.4, -2" up="0, 1, 0"/></transform>
        <float name="fov" value="35"/>
        <float name="scale" value="12"/>
        <texture type="bitmap" name="irradiance">
            <string name="filename" value="../textures/slide.png"/>
        </texture>
    </emitter>
    <emitter type="spot">
        <transform name="to_world"><lookat origin="1.8, 3.2, 1.5" target="1.0, 0, 0.2" up="0, 0, -1"/></transform>
        <rgb name="intensity" value="12"/>
        <float name="cutoff_angle" value="35"/>
        <float name="beam_width" value="25"/>
        <texture type="bitmap" name="texture">
            <string name="filename" value="../textures/slide.png"/>
        </texture>
    </emitter>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.6" y="0.3" z="1"/><rotate y="1" angle="30"/><translate x="-2" y="1.3" z="-0.5"/></transform>
        <emitter type="area">
            <texture type="bitmap" name="radiance">
                <string name="filename" value="../textures/glow.exr"/>
            </texture>
        </emitter>
    </shape>
</scene>
