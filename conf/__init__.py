"""Config groups; a package only so the wheel ships them as cpgexp.conf (cpgexp.resources)."""
