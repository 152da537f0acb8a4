# A typical, securely attached family dog: calm, friendly towards strangers, strongly attached.
name        typical-secure
description Typical secure dog (Topal et al. 1998: the secure end of the secure-insecure axis)
anxiety     0.3   # 0 calm ... 1 nervous
acceptance  0.7   # 0 unfriendly ... 1 friendly towards the stranger
attachment  0.8   # 0 weak ... 1 strong attachment to the owner
