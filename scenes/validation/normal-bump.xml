<?xml version="1.0" encoding="utf-8"?>
<!-- The BSDFs that wrap other BSDFs: a bump-mapped diffuse wall and sphere (heightmap.png,
     raw), a normal-mapped rough aluminium sphere (normalmap.png, raw), a blend of rough gold
     and rough copper by checker.png, a mask with holes and a half-opaque band (opacity.png)
     over a two-sided diffuse, and a two-sided rectangle seen from its back (diffuse front,
     rough gold back); under a rectangular area light and a uniform environment.
     Two choices avoid bugs of Mitsuba 3.6.4's path tracer (docs/validation.md): the blend's
     two BSDFs sample the same density (its blendbsdf biases MIS otherwise), and emitters are
     not hidden (with hide_emitters it drops camera paths whose first scattering passed
     through a mask and that end before scattering again). Nothing shows the environment
     directly. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>
    <default name="hide_emitters" value="false"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
        <boolean name="hide_emitters" value="$hide_emitters"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 1.6, 6.5" target="0, 1, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <texture type="bitmap" id="height">
        <string name="filename" value="../textures/heightmap.png"/>
        <boolean name="raw" value="true"/>
    </texture>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.45"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="2"/><translate y="2" z="-1.5"/></transform>
        <bsdf type="bumpmap">
            <ref id="height"/>
            <float name="scale" value="0.3"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.65, 0.55"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="3" y="1"/><rotate x="1" angle="60"/><translate y="5" z="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="3"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.25, 0.3, 0.4"/></emitter>

    <shape type="sphere"><point name="center" value="-1.5, 0.65, 0"/><float name="radius" value="0.65"/>
        <bsdf type="normalmap">
            <texture type="bitmap" name="normalmap">
                <string name="filename" value="../textures/normalmap.png"/>
                <boolean name="raw" value="true"/>
            </texture>
            <bsdf type="roughconductor"><string name="material" value="Al"/><float name="alpha" value="0.2"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" value="1.5, 0.65, 0"/><float name="radius" value="0.65"/>
        <bsdf type="bumpmap">
            <ref id="height"/>
            <float name="scale" value="0.15"/>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.8, 0.5, 0.3"/></bsdf>
        </bsdf>
    </shape>
    <shape type="sphere"><point name="center" value="0, 0.45, 1.2"/><float name="radius" value="0.45"/>
        <bsdf type="blendbsdf">
            <texture type="bitmap" name="weight"><string name="filename" value="../textures/checker.png"/></texture>
            <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.15"/></bsdf>
            <bsdf type="roughconductor"><string name="material" value="Cu"/><float name="alpha" value="0.15"/></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.6"/><translate y="1.2" z="-0.6"/></transform>
        <bsdf type="mask">
            <texture type="bitmap" name="opacity"><string name="filename" value="../textures/opacity.png"/></texture>
            <bsdf type="twosided"><bsdf type="diffuse"><rgb name="reflectance" value="0.3, 0.4, 0.8"/></bsdf></bsdf>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="0.5" y="0.35"/><rotate x="1" angle="158"/><translate x="-0.2" y="2.5" z="0.2"/></transform>
        <bsdf type="twosided">
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9"/></bsdf>
            <bsdf type="roughconductor"><string name="material" value="Au"/><float name="alpha" value="0.25"/></bsdf>
        </bsdf>
    </shape>
</scene>
