<?xml version="1.0" encoding="utf-8"?>
<!-- Mitsuba's `direct` integrator: direct light only, emitter and BSDF samples combined by
     MIS. Diffuse, rough-conductor and plastic spheres on a floor under a rectangular area
     light, a small spherical light and a dim uniform sky; the area light is seen directly. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="emitter_samples" value="2"/>
    <default name="bsdf_samples" value="1"/>

    <integrator type="direct">
        <integer name="emitter_samples" value="$emitter_samples"/>
        <integer name="bsdf_samples" value="$bsdf_samples"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2.5, 7" target="0, 0.7, 0" up="0, 1, 0"/></transform>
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
        <transform name="to_world"><scale x="1.5" y="0.6"/><rotate x="1" angle="60"/><translate x="-0.5" y="3.2" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="4, 3.6, 3"/></emitter>
    </shape>
    <shape type="sphere"><point name="center" value="2.2, 1.6, -0.5"/><float name="radius" value="0.15"/>
        <emitter type="area"><rgb name="radiance" value="20, 25, 40"/></emitter></shape>
    <emitter type="constant"><rgb name="radiance" value="0.1, 0.12, 0.15"/></emitter>

    <shape type="sphere"><point name="center" value="-1.4, 0.6, 0"/><float name="radius" value="0.6"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.3, 0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="0, 0.6, 0"/><float name="radius" value="0.6"/>
        <bsdf type="roughconductor"><string name="material" value="Cu"/><float name="alpha" value="0.2"/></bsdf></shape>
    <shape type="sphere"><point name="center" value="1.4, 0.6, 0"/><float name="radius" value="0.6"/>
        <bsdf type="roughplastic"><rgb name="diffuse_reflectance" value="0.2, 0.3, 0.6"/><float name="alpha" value="0.1"/></bsdf></shape>
</scene>
