name: ok
description: "a\Nb\_c"
