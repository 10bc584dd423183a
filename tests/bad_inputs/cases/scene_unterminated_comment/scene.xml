<world>
<!-- never closed
<group/>
</world>
