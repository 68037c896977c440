"""Robot models; a package only so the wheel ships them as cpgexp.urdf (cpgexp.resources)."""
