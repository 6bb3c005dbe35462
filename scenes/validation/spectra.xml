<?xml version="1.0" encoding="utf-8"?>
<!-- Spectrum objects as Mitsuba's RGB variants read them: a `uniform` emission (taken as
     given, unlike <spectrum value=...>, whose flat emission becomes illuminant E's white), a
     `d65` sky (its scale), `srgb` reflectances and unbounded srgb eta and k of a rough
     conductor, a `uniform` floor. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="3"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.5, 5" target="0, 0.7, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <shape type="sphere">
        <point name="center" value="-0.9, 0.8, 0"/><float name="radius" value="0.8"/>
        <bsdf type="diffuse">
            <spectrum type="srgb" name="reflectance"><rgb name="color" value="0.8, 0.3, 0.1"/></spectrum>
        </bsdf>
    </shape>
    <shape type="sphere">
        <point name="center" value="0.9, 0.8, 0"/><float name="radius" value="0.8"/>
        <bsdf type="roughconductor">
            <float name="alpha" value="0.2"/>
            <spectrum type="srgb" name="eta">
                <rgb name="color" value="0.2, 0.9, 1.5"/><boolean name="unbounded" value="true"/>
            </spectrum>
            <spectrum type="srgb" name="k">
                <rgb name="color" value="3.9, 2.4, 2.0"/><boolean name="unbounded" value="true"/>
            </spectrum>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse">
            <spectrum type="uniform" name="reflectance"><float name="value" value="0.5"/></spectrum>
        </bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="1.2" y="0.5"/><rotate x="1" angle="70"/><translate y="3" z="1.5"/></transform>
        <emitter type="area">
            <spectrum type="uniform" name="radiance"><float name="value" value="6"/></spectrum>
        </emitter>
    </shape>
    <emitter type="constant">
        <spectrum type="d65" name="radiance"><float name="scale" value="0.3"/></spectrum>
    </emitter>
</scene>
