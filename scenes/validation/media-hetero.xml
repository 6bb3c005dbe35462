<?xml version="1.0" encoding="utf-8"?>
<!-- A heterogeneous medium rendered by volpath: smoke (scenes/volumes/smoke.vol, a 32^3 grid
     made by tools/make_volumes.py, largest value 1, trilinear) scaled to extinction 16 at its
     densest, which makes optical thicknesses up to about 7 through the cloud; albedo
     0.95/0.9/0.8 from a constvolume, hg phase function g = 0.3. The grid fills the box of a
     null-boundary cube floating just above a diffuse floor, under a rectangular area light and
     a dim uniform sky. -->
<scene version="3.0.0">
    <default name="spp" value="64"/>
    <default name="res" value="64"/>
    <default name="max_depth" value="4"/>

    <integrator type="volpath">
        <integer name="max_depth" value="$max_depth"/>
    </integrator>
    <sensor type="perspective">
        <float name="fov" value="30"/>
        <transform name="to_world"><lookat origin="0.5, 1.7, 3.8" target="0, 0.8, 0" up="0, 1, 0"/></transform>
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
        <transform name="to_world"><scale x="1.5" y="1"/><rotate x="1" angle="70"/><translate x="-0.8" y="4" z="1.2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1"/></emitter>

    <shape type="cube">
        <transform name="to_world"><scale value="0.8"/><translate y="0.82"/></transform>
        <bsdf type="null"/>
        <medium type="heterogeneous" name="interior">
            <volume type="gridvolume" name="sigma_t">
                <string name="filename" value="../volumes/smoke.vol"/>
                <transform name="to_world"><scale value="1.6"/><translate x="-0.8" y="0.02" z="-0.8"/></transform>
            </volume>
            <float name="scale" value="16"/>
            <volume type="constvolume" name="albedo">
                <rgb name="value" value="0.95, 0.9, 0.8"/>
            </volume>
            <phase type="hg"><float name="g" value="0.3"/></phase>
        </medium>
    </shape>
</scene>
