<?xml version="1.0" encoding="utf-8"?>
<!-- A strongly chromatic medium, the case of volpathmis's spectral MIS: sigma_t 0.5 / 3 / 10
     (through scale: Mitsuba takes RGB values up to 1), albedo 0.95 / 0.9 / 0.8, isotropic,
     fills a ball behind a null boundary (which shadow rays cross) on the left and a cube
     behind a smooth dielectric (ior 1.33) on the right. A diffuse floor under a rectangular
     area light and a dim uniform sky. The reference is Mitsuba 3's volpathmis; the tests also
     render it with volpath. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="6"/>

    <integrator type="volpathmis">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="36"/>
        <transform name="to_world"><lookat origin="0, 2.2, 7" target="0, 0.7, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>

    <medium type="homogeneous" id="chromatic">
        <rgb name="sigma_t" value="0.05, 0.3, 1"/><float name="scale" value="10"/>
        <rgb name="albedo" value="0.95, 0.9, 0.8"/>
    </medium>

    <shape type="rectangle">
        <transform name="to_world"><scale value="6"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale x="2" y="1.2"/><rotate x="1" angle="70"/><translate y="4.5" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.15"/></emitter>

    <shape type="sphere">
        <point name="center" value="-1.1, 0.82, 0"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
        <ref name="interior" id="chromatic"/>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.6"/><rotate y="1" angle="30"/><translate x="1.1" y="0.62"/></transform>
        <bsdf type="dielectric"><float name="int_ior" value="1.33"/></bsdf>
        <ref name="interior" id="chromatic"/>
    </shape>
</scene>
