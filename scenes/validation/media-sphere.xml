<?xml version="1.0" encoding="utf-8"?>
<!-- Participating media rendered by volpath: on the left a translucent sphere, a smooth
     dielectric (ior 1.5) holding a dense, highly scattering isotropic medium (sigma_t 5, optical
     diameter 8, albedo up to 0.95); on the right a fog ball behind a null boundary with a
     forward-scattering (hg, g = 0.6), slightly chromatic medium (Mitsuba takes RGB values up to 1, hence scale), which shadow rays cross. A
     diffuse floor under a rectangular area light and a dim uniform sky. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="6"/>

    <integrator type="volpath">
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
        <bsdf type="dielectric"><float name="int_ior" value="1.5"/></bsdf>
        <medium type="homogeneous" name="interior">
            <float name="sigma_t" value="5"/><rgb name="albedo" value="0.95, 0.85, 0.7"/>
        </medium>
    </shape>
    <shape type="sphere">
        <point name="center" value="1.1, 0.82, 0"/><float name="radius" value="0.8"/>
        <bsdf type="null"/>
        <medium type="homogeneous" name="interior">
            <rgb name="sigma_t" value="0.5, 0.75, 1"/><float name="scale" value="2"/><rgb name="albedo" value="0.8"/>
            <phase type="hg"><float name="g" value="0.6"/></phase>
        </medium>
    </shape>
</scene>
