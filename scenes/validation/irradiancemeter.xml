<?xml version="1.0" encoding="utf-8"?>
<!-- The `irradiancemeter` sensor: the irradiance averaged over a small disk lying on the floor
     beside a diffuse sphere lit by a rectangular light and a dim sky (the radiancemeter scene's
     geometry; a 1x1 film). -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="max_depth" value="3"/>

    <integrator type="path">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <shape type="disk">
        <transform name="to_world"><scale value="0.3"/><rotate x="1" angle="-90"/><translate x="0.9" y="0.001" z="0.3"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
        <sensor type="irradiancemeter">
            <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
            <film type="hdrfilm">
                <integer name="width" value="1"/><integer name="height" value="1"/>
                <rfilter type="box"/>
            </film>
        </sensor>
    </shape>

    <shape type="sphere">
        <point name="center" value="0, 0.8, 0"/><float name="radius" value="0.8"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.7, 0.5, 0.3"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><scale value="0.5"/><rotate x="1" angle="60"/><translate x="1" y="2.5" z="1.5"/></transform>
        <emitter type="area"><rgb name="radiance" value="8, 7, 6"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.2"/></emitter>
</scene>
