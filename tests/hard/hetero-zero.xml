<?xml version="1.0" encoding="utf-8"?>
<!-- A heterogeneous medium whose grid (tests/hard/volumes/zero.vol, 4^3 zeros) is empty: a zero majorant, so tracking never collides; the box must look like its null boundary alone, over a diffuse floor lit by an area light. -->
<scene version="3.0.0">
    <default name="spp" value="4"/>
    <default name="res" value="16"/>
    <default name="max_depth" value="8"/>

    <integrator type="volpath"><integer name="max_depth" value="$max_depth"/></integrator>
    <sensor type="perspective">
        <float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 5" target="0, 0.5, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="$spp"/></sampler>
        <film type="hdrfilm">
            <integer name="width" value="$res"/><integer name="height" value="$res"/>
            <rfilter type="box"/>
        </film>
    </sensor>
    <shape type="rectangle">
        <transform name="to_world"><scale value="4"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
    </shape>
    <shape type="rectangle">
        <transform name="to_world"><rotate x="1" angle="90"/><translate y="3"/></transform>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
    <shape type="cube">
        <transform name="to_world"><scale value="0.5"/><translate y="0.5"/></transform>
        <bsdf type="null"/>
        <medium type="heterogeneous" name="interior">
            <volume type="gridvolume" name="sigma_t">
                <string name="filename" value="volumes/zero.vol"/>
                <transform name="to_world"><translate x="-0.5" z="-0.5"/></transform>
            </volume>
            <float name="scale" value="1"/>
            <float name="albedo" value="0.9"/>
        </medium>
    </shape>
</scene>
