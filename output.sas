begin_version
3
end_version
begin_metric
0
end_metric
456
begin_variable
var0
-1
8
Atom facing(s0)
Atom facing(s1)
Atom facing(s2)
Atom facing(s3)
Atom facing(s4)
Atom facing(s5)
Atom facing(s6)
Atom facing(s7)
end_variable
begin_variable
var1
-1
2
Atom robot-at(k-m2, k-m2)
NegatedAtom robot-at(k-m2, k-m2)
end_variable
begin_variable
var2
-1
2
Atom robot-at(k-m2, k-p2)
NegatedAtom robot-at(k-m2, k-p2)
end_variable
begin_variable
var3
-1
2
Atom robot-at(k-p2, k-p2)
NegatedAtom robot-at(k-p2, k-p2)
end_variable
begin_variable
var4
-1
2
Atom robot-at(k-p2, k-m2)
NegatedAtom robot-at(k-p2, k-m2)
end_variable
begin_variable
var5
-1
2
Atom robot-at(k-m3, k-p0)
NegatedAtom robot-at(k-m3, k-p0)
end_variable
begin_variable
var6
-1
2
Atom robot-at(k-p0, k-p3)
NegatedAtom robot-at(k-p0, k-p3)
end_variable
begin_variable
var7
-1
2
Atom robot-at(k-p3, k-p0)
NegatedAtom robot-at(k-p3, k-p0)
end_variable
begin_variable
var8
-1
2
Atom robot-at(k-p0, k-m3)
NegatedAtom robot-at(k-p0, k-m3)
end_variable
begin_variable
var9
-1
2
Atom robot-at(k-m1, k-m8)
NegatedAtom robot-at(k-m1, k-m8)
end_variable
begin_variable
var10
-1
2
Atom robot-at(k-m1, k-p8)
NegatedAtom robot-at(k-m1, k-p8)
end_variable
begin_variable
var11
-1
2
Atom robot-at(k-m4, k-m7)
NegatedAtom robot-at(k-m4, k-m7)
end_variable
begin_variable
var12
-1
2
Atom robot-at(k-m4, k-p7)
NegatedAtom robot-at(k-m4, k-p7)
end_variable
begin_variable
var13
-1
2
Atom robot-at(k-m7, k-m4)
NegatedAtom robot-at(k-m7, k-m4)
end_variable
begin_variable
var14
-1
2
Atom robot-at(k-m8, k-m1)
NegatedAtom robot-at(k-m8, k-m1)
end_variable
begin_variable
var15
-1
2
Atom robot-at(k-m8, k-p1)
NegatedAtom robot-at(k-m8, k-p1)
end_variable
begin_variable
var16
-1
2
Atom robot-at(k-m8, k-p0)
NegatedAtom robot-at(k-m8, k-p0)
end_variable
begin_variable
var17
-1
2
Atom robot-at(k-m7, k-p4)
NegatedAtom robot-at(k-m7, k-p4)
end_variable
begin_variable
var18
-1
2
Atom robot-at(k-p1, k-p8)
NegatedAtom robot-at(k-p1, k-p8)
end_variable
begin_variable
var19
-1
2
Atom robot-at(k-p0, k-p8)
NegatedAtom robot-at(k-p0, k-p8)
end_variable
begin_variable
var20
-1
2
Atom robot-at(k-p1, k-m8)
NegatedAtom robot-at(k-p1, k-m8)
end_variable
begin_variable
var21
-1
2
Atom robot-at(k-p0, k-m8)
NegatedAtom robot-at(k-p0, k-m8)
end_variable
begin_variable
var22
-1
2
Atom robot-at(k-p4, k-m7)
NegatedAtom robot-at(k-p4, k-m7)
end_variable
begin_variable
var23
-1
2
Atom robot-at(k-p4, k-p7)
NegatedAtom robot-at(k-p4, k-p7)
end_variable
begin_variable
var24
-1
2
Atom robot-at(k-p7, k-m4)
NegatedAtom robot-at(k-p7, k-m4)
end_variable
begin_variable
var25
-1
2
Atom robot-at(k-p7, k-p4)
NegatedAtom robot-at(k-p7, k-p4)
end_variable
begin_variable
var26
-1
2
Atom robot-at(k-p8, k-p1)
NegatedAtom robot-at(k-p8, k-p1)
end_variable
begin_variable
var27
-1
2
Atom robot-at(k-p8, k-m1)
NegatedAtom robot-at(k-p8, k-m1)
end_variable
begin_variable
var28
-1
2
Atom robot-at(k-p8, k-p0)
NegatedAtom robot-at(k-p8, k-p0)
end_variable
begin_variable
var29
-1
2
Atom robot-at(k-m3, k-m7)
NegatedAtom robot-at(k-m3, k-m7)
end_variable
begin_variable
var30
-1
2
Atom robot-at(k-m5, k-m6)
NegatedAtom robot-at(k-m5, k-m6)
end_variable
begin_variable
var31
-1
2
Atom robot-at(k-m6, k-m5)
NegatedAtom robot-at(k-m6, k-m5)
end_variable
begin_variable
var32
-1
2
Atom robot-at(k-m3, k-p7)
NegatedAtom robot-at(k-m3, k-p7)
end_variable
begin_variable
var33
-1
2
Atom robot-at(k-m5, k-p6)
NegatedAtom robot-at(k-m5, k-p6)
end_variable
begin_variable
var34
-1
2
Atom robot-at(k-m6, k-p5)
NegatedAtom robot-at(k-m6, k-p5)
end_variable
begin_variable
var35
-1
2
Atom robot-at(k-m7, k-m3)
NegatedAtom robot-at(k-m7, k-m3)
end_variable
begin_variable
var36
-1
2
Atom robot-at(k-m7, k-p3)
NegatedAtom robot-at(k-m7, k-p3)
end_variable
begin_variable
var37
-1
2
Atom robot-at(k-p3, k-m7)
NegatedAtom robot-at(k-p3, k-m7)
end_variable
begin_variable
var38
-1
2
Atom robot-at(k-p5, k-m6)
NegatedAtom robot-at(k-p5, k-m6)
end_variable
begin_variable
var39
-1
2
Atom robot-at(k-p6, k-m5)
NegatedAtom robot-at(k-p6, k-m5)
end_variable
begin_variable
var40
-1
2
Atom robot-at(k-p3, k-p7)
NegatedAtom robot-at(k-p3, k-p7)
end_variable
begin_variable
var41
-1
2
Atom robot-at(k-p5, k-p6)
NegatedAtom robot-at(k-p5, k-p6)
end_variable
begin_variable
var42
-1
2
Atom robot-at(k-p6, k-p5)
NegatedAtom robot-at(k-p6, k-p5)
end_variable
begin_variable
var43
-1
2
Atom robot-at(k-p7, k-m3)
NegatedAtom robot-at(k-p7, k-m3)
end_variable
begin_variable
var44
-1
2
Atom robot-at(k-p7, k-p3)
NegatedAtom robot-at(k-p7, k-p3)
end_variable
begin_variable
var45
-1
2
Atom robot-at(k-m2, k-m7)
NegatedAtom robot-at(k-m2, k-m7)
end_variable
begin_variable
var46
-1
2
Atom robot-at(k-m4, k-m6)
NegatedAtom robot-at(k-m4, k-m6)
end_variable
begin_variable
var47
-1
2
Atom robot-at(k-m2, k-p7)
NegatedAtom robot-at(k-m2, k-p7)
end_variable
begin_variable
var48
-1
2
Atom robot-at(k-m4, k-p6)
NegatedAtom robot-at(k-m4, k-p6)
end_variable
begin_variable
var49
-1
2
Atom robot-at(k-m6, k-m4)
NegatedAtom robot-at(k-m6, k-m4)
end_variable
begin_variable
var50
-1
2
Atom robot-at(k-m5, k-m5)
NegatedAtom robot-at(k-m5, k-m5)
end_variable
begin_variable
var51
-1
2
Atom robot-at(k-m7, k-m2)
NegatedAtom robot-at(k-m7, k-m2)
end_variable
begin_variable
var52
-1
2
Atom robot-at(k-m6, k-p4)
NegatedAtom robot-at(k-m6, k-p4)
end_variable
begin_variable
var53
-1
2
Atom robot-at(k-m5, k-p5)
NegatedAtom robot-at(k-m5, k-p5)
end_variable
begin_variable
var54
-1
2
Atom robot-at(k-m7, k-p2)
NegatedAtom robot-at(k-m7, k-p2)
end_variable
begin_variable
var55
-1
2
Atom robot-at(k-p2, k-m7)
NegatedAtom robot-at(k-p2, k-m7)
end_variable
begin_variable
var56
-1
2
Atom robot-at(k-p4, k-m6)
NegatedAtom robot-at(k-p4, k-m6)
end_variable
begin_variable
var57
-1
2
Atom robot-at(k-p2, k-p7)
NegatedAtom robot-at(k-p2, k-p7)
end_variable
begin_variable
var58
-1
2
Atom robot-at(k-p4, k-p6)
NegatedAtom robot-at(k-p4, k-p6)
end_variable
begin_variable
var59
-1
2
Atom robot-at(k-p6, k-m4)
NegatedAtom robot-at(k-p6, k-m4)
end_variable
begin_variable
var60
-1
2
Atom robot-at(k-p5, k-m5)
NegatedAtom robot-at(k-p5, k-m5)
end_variable
begin_variable
var61
-1
2
Atom robot-at(k-p7, k-m2)
NegatedAtom robot-at(k-p7, k-m2)
end_variable
begin_variable
var62
-1
2
Atom robot-at(k-p6, k-p4)
NegatedAtom robot-at(k-p6, k-p4)
end_variable
begin_variable
var63
-1
2
Atom robot-at(k-p5, k-p5)
NegatedAtom robot-at(k-p5, k-p5)
end_variable
begin_variable
var64
-1
2
Atom robot-at(k-p7, k-p2)
NegatedAtom robot-at(k-p7, k-p2)
end_variable
begin_variable
var65
-1
2
Atom robot-at(k-m1, k-m7)
NegatedAtom robot-at(k-m1, k-m7)
end_variable
begin_variable
var66
-1
2
Atom robot-at(k-m3, k-m6)
NegatedAtom robot-at(k-m3, k-m6)
end_variable
begin_variable
var67
-1
2
Atom robot-at(k-m1, k-p7)
NegatedAtom robot-at(k-m1, k-p7)
end_variable
begin_variable
var68
-1
2
Atom robot-at(k-m3, k-p6)
NegatedAtom robot-at(k-m3, k-p6)
end_variable
begin_variable
var69
-1
2
Atom robot-at(k-m6, k-m3)
NegatedAtom robot-at(k-m6, k-m3)
end_variable
begin_variable
var70
-1
2
Atom robot-at(k-m7, k-m1)
NegatedAtom robot-at(k-m7, k-m1)
end_variable
begin_variable
var71
-1
2
Atom robot-at(k-m6, k-p3)
NegatedAtom robot-at(k-m6, k-p3)
end_variable
begin_variable
var72
-1
2
Atom robot-at(k-m7, k-p1)
NegatedAtom robot-at(k-m7, k-p1)
end_variable
begin_variable
var73
-1
2
Atom robot-at(k-m7, k-p0)
NegatedAtom robot-at(k-m7, k-p0)
end_variable
begin_variable
var74
-1
2
Atom robot-at(k-p1, k-m7)
NegatedAtom robot-at(k-p1, k-m7)
end_variable
begin_variable
var75
-1
2
Atom robot-at(k-p0, k-m7)
NegatedAtom robot-at(k-p0, k-m7)
end_variable
begin_variable
var76
-1
2
Atom robot-at(k-p3, k-m6)
NegatedAtom robot-at(k-p3, k-m6)
end_variable
begin_variable
var77
-1
2
Atom robot-at(k-p1, k-p7)
NegatedAtom robot-at(k-p1, k-p7)
end_variable
begin_variable
var78
-1
2
Atom robot-at(k-p0, k-p7)
NegatedAtom robot-at(k-p0, k-p7)
end_variable
begin_variable
var79
-1
2
Atom robot-at(k-p3, k-p6)
NegatedAtom robot-at(k-p3, k-p6)
end_variable
begin_variable
var80
-1
2
Atom robot-at(k-p6, k-m3)
NegatedAtom robot-at(k-p6, k-m3)
end_variable
begin_variable
var81
-1
2
Atom robot-at(k-p7, k-m1)
NegatedAtom robot-at(k-p7, k-m1)
end_variable
begin_variable
var82
-1
2
Atom robot-at(k-p6, k-p3)
NegatedAtom robot-at(k-p6, k-p3)
end_variable
begin_variable
var83
-1
2
Atom robot-at(k-p7, k-p1)
NegatedAtom robot-at(k-p7, k-p1)
end_variable
begin_variable
var84
-1
2
Atom robot-at(k-p7, k-p0)
NegatedAtom robot-at(k-p7, k-p0)
end_variable
begin_variable
var85
-1
2
Atom robot-at(k-m2, k-m6)
NegatedAtom robot-at(k-m2, k-m6)
end_variable
begin_variable
var86
-1
2
Atom robot-at(k-m4, k-m5)
NegatedAtom robot-at(k-m4, k-m5)
end_variable
begin_variable
var87
-1
2
Atom robot-at(k-m5, k-m4)
NegatedAtom robot-at(k-m5, k-m4)
end_variable
begin_variable
var88
-1
2
Atom robot-at(k-m2, k-p6)
NegatedAtom robot-at(k-m2, k-p6)
end_variable
begin_variable
var89
-1
2
Atom robot-at(k-m4, k-p5)
NegatedAtom robot-at(k-m4, k-p5)
end_variable
begin_variable
var90
-1
2
Atom robot-at(k-m5, k-p4)
NegatedAtom robot-at(k-m5, k-p4)
end_variable
begin_variable
var91
-1
2
Atom robot-at(k-m6, k-m2)
NegatedAtom robot-at(k-m6, k-m2)
end_variable
begin_variable
var92
-1
2
Atom robot-at(k-m6, k-p2)
NegatedAtom robot-at(k-m6, k-p2)
end_variable
begin_variable
var93
-1
2
Atom robot-at(k-p2, k-m6)
NegatedAtom robot-at(k-p2, k-m6)
end_variable
begin_variable
var94
-1
2
Atom robot-at(k-p4, k-m5)
NegatedAtom robot-at(k-p4, k-m5)
end_variable
begin_variable
var95
-1
2
Atom robot-at(k-p5, k-m4)
NegatedAtom robot-at(k-p5, k-m4)
end_variable
begin_variable
var96
-1
2
Atom robot-at(k-p2, k-p6)
NegatedAtom robot-at(k-p2, k-p6)
end_variable
begin_variable
var97
-1
2
Atom robot-at(k-p4, k-p5)
NegatedAtom robot-at(k-p4, k-p5)
end_variable
begin_variable
var98
-1
2
Atom robot-at(k-p5, k-p4)
NegatedAtom robot-at(k-p5, k-p4)
end_variable
begin_variable
var99
-1
2
Atom robot-at(k-p6, k-m2)
NegatedAtom robot-at(k-p6, k-m2)
end_variable
begin_variable
var100
-1
2
Atom robot-at(k-p6, k-p2)
NegatedAtom robot-at(k-p6, k-p2)
end_variable
begin_variable
var101
-1
2
Atom robot-at(k-m1, k-m6)
NegatedAtom robot-at(k-m1, k-m6)
end_variable
begin_variable
var102
-1
2
Atom robot-at(k-m3, k-m5)
NegatedAtom robot-at(k-m3, k-m5)
end_variable
begin_variable
var103
-1
2
Atom robot-at(k-m1, k-p6)
NegatedAtom robot-at(k-m1, k-p6)
end_variable
begin_variable
var104
-1
2
Atom robot-at(k-m3, k-p5)
NegatedAtom robot-at(k-m3, k-p5)
end_variable
begin_variable
var105
-1
2
Atom robot-at(k-m5, k-m3)
NegatedAtom robot-at(k-m5, k-m3)
end_variable
begin_variable
var106
-1
2
Atom robot-at(k-m4, k-m4)
NegatedAtom robot-at(k-m4, k-m4)
end_variable
begin_variable
var107
-1
2
Atom robot-at(k-m6, k-m1)
NegatedAtom robot-at(k-m6, k-m1)
end_variable
begin_variable
var108
-1
2
Atom robot-at(k-m5, k-p3)
NegatedAtom robot-at(k-m5, k-p3)
end_variable
begin_variable
var109
-1
2
Atom robot-at(k-m4, k-p4)
NegatedAtom robot-at(k-m4, k-p4)
end_variable
begin_variable
var110
-1
2
Atom robot-at(k-m6, k-p1)
NegatedAtom robot-at(k-m6, k-p1)
end_variable
begin_variable
var111
-1
2
Atom robot-at(k-m6, k-p0)
NegatedAtom robot-at(k-m6, k-p0)
end_variable
begin_variable
var112
-1
2
Atom robot-at(k-p1, k-m6)
NegatedAtom robot-at(k-p1, k-m6)
end_variable
begin_variable
var113
-1
2
Atom robot-at(k-p0, k-m6)
NegatedAtom robot-at(k-p0, k-m6)
end_variable
begin_variable
var114
-1
2
Atom robot-at(k-p3, k-m5)
NegatedAtom robot-at(k-p3, k-m5)
end_variable
begin_variable
var115
-1
2
Atom robot-at(k-p1, k-p6)
NegatedAtom robot-at(k-p1, k-p6)
end_variable
begin_variable
var116
-1
2
Atom robot-at(k-p0, k-p6)
NegatedAtom robot-at(k-p0, k-p6)
end_variable
begin_variable
var117
-1
2
Atom robot-at(k-p3, k-p5)
NegatedAtom robot-at(k-p3, k-p5)
end_variable
begin_variable
var118
-1
2
Atom robot-at(k-p5, k-m3)
NegatedAtom robot-at(k-p5, k-m3)
end_variable
begin_variable
var119
-1
2
Atom robot-at(k-p4, k-m4)
NegatedAtom robot-at(k-p4, k-m4)
end_variable
begin_variable
var120
-1
2
Atom robot-at(k-p6, k-m1)
NegatedAtom robot-at(k-p6, k-m1)
end_variable
begin_variable
var121
-1
2
Atom robot-at(k-p5, k-p3)
NegatedAtom robot-at(k-p5, k-p3)
end_variable
begin_variable
var122
-1
2
Atom robot-at(k-p4, k-p4)
NegatedAtom robot-at(k-p4, k-p4)
end_variable
begin_variable
var123
-1
2
Atom robot-at(k-p6, k-p1)
NegatedAtom robot-at(k-p6, k-p1)
end_variable
begin_variable
var124
-1
2
Atom robot-at(k-p6, k-p0)
NegatedAtom robot-at(k-p6, k-p0)
end_variable
begin_variable
var125
-1
2
Atom robot-at(k-m2, k-m5)
NegatedAtom robot-at(k-m2, k-m5)
end_variable
begin_variable
var126
-1
2
Atom robot-at(k-m3, k-m4)
NegatedAtom robot-at(k-m3, k-m4)
end_variable
begin_variable
var127
-1
2
Atom robot-at(k-m2, k-m4)
NegatedAtom robot-at(k-m2, k-m4)
end_variable
begin_variable
var128
-1
2
Atom robot-at(k-m3, k-m3)
NegatedAtom robot-at(k-m3, k-m3)
end_variable
begin_variable
var129
-1
2
Atom robot-at(k-m4, k-m3)
NegatedAtom robot-at(k-m4, k-m3)
end_variable
begin_variable
var130
-1
2
Atom robot-at(k-m1, k-m4)
NegatedAtom robot-at(k-m1, k-m4)
end_variable
begin_variable
var131
-1
2
Atom robot-at(k-m1, k-m5)
NegatedAtom robot-at(k-m1, k-m5)
end_variable
begin_variable
var132
-1
2
Atom robot-at(k-m4, k-m2)
NegatedAtom robot-at(k-m4, k-m2)
end_variable
begin_variable
var133
-1
2
Atom robot-at(k-m5, k-m2)
NegatedAtom robot-at(k-m5, k-m2)
end_variable
begin_variable
var134
-1
2
Atom robot-at(k-p0, k-m4)
NegatedAtom robot-at(k-p0, k-m4)
end_variable
begin_variable
var135
-1
2
Atom robot-at(k-p0, k-m5)
NegatedAtom robot-at(k-p0, k-m5)
end_variable
begin_variable
var136
-1
2
Atom robot-at(k-m4, k-m1)
NegatedAtom robot-at(k-m4, k-m1)
end_variable
begin_variable
var137
-1
2
Atom robot-at(k-m5, k-m1)
NegatedAtom robot-at(k-m5, k-m1)
end_variable
begin_variable
var138
-1
2
Atom robot-at(k-p1, k-m4)
NegatedAtom robot-at(k-p1, k-m4)
end_variable
begin_variable
var139
-1
2
Atom robot-at(k-p1, k-m5)
NegatedAtom robot-at(k-p1, k-m5)
end_variable
begin_variable
var140
-1
2
Atom robot-at(k-p2, k-m5)
NegatedAtom robot-at(k-p2, k-m5)
end_variable
begin_variable
var141
-1
2
Atom robot-at(k-p2, k-m4)
NegatedAtom robot-at(k-p2, k-m4)
end_variable
begin_variable
var142
-1
2
Atom robot-at(k-p3, k-m4)
NegatedAtom robot-at(k-p3, k-m4)
end_variable
begin_variable
var143
-1
2
Atom robot-at(k-p3, k-m3)
NegatedAtom robot-at(k-p3, k-m3)
end_variable
begin_variable
var144
-1
2
Atom robot-at(k-p4, k-m3)
NegatedAtom robot-at(k-p4, k-m3)
end_variable
begin_variable
var145
-1
2
Atom robot-at(k-m4, k-p0)
NegatedAtom robot-at(k-m4, k-p0)
end_variable
begin_variable
var146
-1
2
Atom robot-at(k-m5, k-p0)
NegatedAtom robot-at(k-m5, k-p0)
end_variable
begin_variable
var147
-1
2
Atom robot-at(k-p4, k-m2)
NegatedAtom robot-at(k-p4, k-m2)
end_variable
begin_variable
var148
-1
2
Atom robot-at(k-p5, k-m2)
NegatedAtom robot-at(k-p5, k-m2)
end_variable
begin_variable
var149
-1
2
Atom robot-at(k-m4, k-p1)
NegatedAtom robot-at(k-m4, k-p1)
end_variable
begin_variable
var150
-1
2
Atom robot-at(k-m5, k-p1)
NegatedAtom robot-at(k-m5, k-p1)
end_variable
begin_variable
var151
-1
2
Atom robot-at(k-m5, k-p2)
NegatedAtom robot-at(k-m5, k-p2)
end_variable
begin_variable
var152
-1
2
Atom robot-at(k-m4, k-p2)
NegatedAtom robot-at(k-m4, k-p2)
end_variable
begin_variable
var153
-1
2
Atom robot-at(k-m4, k-p3)
NegatedAtom robot-at(k-m4, k-p3)
end_variable
begin_variable
var154
-1
2
Atom robot-at(k-m3, k-p3)
NegatedAtom robot-at(k-m3, k-p3)
end_variable
begin_variable
var155
-1
2
Atom robot-at(k-m3, k-p4)
NegatedAtom robot-at(k-m3, k-p4)
end_variable
begin_variable
var156
-1
2
Atom robot-at(k-p4, k-m1)
NegatedAtom robot-at(k-p4, k-m1)
end_variable
begin_variable
var157
-1
2
Atom robot-at(k-p5, k-m1)
NegatedAtom robot-at(k-p5, k-m1)
end_variable
begin_variable
var158
-1
2
Atom robot-at(k-m2, k-p4)
NegatedAtom robot-at(k-m2, k-p4)
end_variable
begin_variable
var159
-1
2
Atom robot-at(k-m2, k-p5)
NegatedAtom robot-at(k-m2, k-p5)
end_variable
begin_variable
var160
-1
2
Atom robot-at(k-p4, k-p0)
NegatedAtom robot-at(k-p4, k-p0)
end_variable
begin_variable
var161
-1
2
Atom robot-at(k-p5, k-p0)
NegatedAtom robot-at(k-p5, k-p0)
end_variable
begin_variable
var162
-1
2
Atom robot-at(k-m1, k-p4)
NegatedAtom robot-at(k-m1, k-p4)
end_variable
begin_variable
var163
-1
2
Atom robot-at(k-m1, k-p5)
NegatedAtom robot-at(k-m1, k-p5)
end_variable
begin_variable
var164
-1
2
Atom robot-at(k-p4, k-p1)
NegatedAtom robot-at(k-p4, k-p1)
end_variable
begin_variable
var165
-1
2
Atom robot-at(k-p5, k-p1)
NegatedAtom robot-at(k-p5, k-p1)
end_variable
begin_variable
var166
-1
2
Atom robot-at(k-p5, k-p2)
NegatedAtom robot-at(k-p5, k-p2)
end_variable
begin_variable
var167
-1
2
Atom robot-at(k-p4, k-p2)
NegatedAtom robot-at(k-p4, k-p2)
end_variable
begin_variable
var168
-1
2
Atom robot-at(k-p4, k-p3)
NegatedAtom robot-at(k-p4, k-p3)
end_variable
begin_variable
var169
-1
2
Atom robot-at(k-p3, k-p3)
NegatedAtom robot-at(k-p3, k-p3)
end_variable
begin_variable
var170
-1
2
Atom robot-at(k-p3, k-p4)
NegatedAtom robot-at(k-p3, k-p4)
end_variable
begin_variable
var171
-1
2
Atom robot-at(k-p0, k-p4)
NegatedAtom robot-at(k-p0, k-p4)
end_variable
begin_variable
var172
-1
2
Atom robot-at(k-p0, k-p5)
NegatedAtom robot-at(k-p0, k-p5)
end_variable
begin_variable
var173
-1
2
Atom robot-at(k-p2, k-p4)
NegatedAtom robot-at(k-p2, k-p4)
end_variable
begin_variable
var174
-1
2
Atom robot-at(k-p1, k-p4)
NegatedAtom robot-at(k-p1, k-p4)
end_variable
begin_variable
var175
-1
2
Atom robot-at(k-p1, k-p5)
NegatedAtom robot-at(k-p1, k-p5)
end_variable
begin_variable
var176
-1
2
Atom robot-at(k-p2, k-p5)
NegatedAtom robot-at(k-p2, k-p5)
end_variable
begin_variable
var177
-1
2
Atom object-at(k-m1, k-p9)
NegatedAtom object-at(k-m1, k-p9)
end_variable
begin_variable
var178
-1
2
Atom object-at(k-m3, k-m9)
NegatedAtom object-at(k-m3, k-m9)
end_variable
begin_variable
var179
-1
2
Atom object-at(k-m5, k-m8)
NegatedAtom object-at(k-m5, k-m8)
end_variable
begin_variable
var180
-1
2
Atom object-at(k-m4, k-p8)
NegatedAtom object-at(k-m4, k-p8)
end_variable
begin_variable
var181
-1
2
Atom object-at(k-m8, k-m5)
NegatedAtom object-at(k-m8, k-m5)
end_variable
begin_variable
var182
-1
2
Atom object-at(k-m6, k-p7)
NegatedAtom object-at(k-m6, k-p7)
end_variable
begin_variable
var183
-1
2
Atom object-at(k-m8, k-p5)
NegatedAtom object-at(k-m8, k-p5)
end_variable
begin_variable
var184
-1
2
Atom object-at(k-m7, k-p6)
NegatedAtom object-at(k-m7, k-p6)
end_variable
begin_variable
var185
-1
2
Atom object-at(k-m9, k-m3)
NegatedAtom object-at(k-m9, k-m3)
end_variable
begin_variable
var186
-1
2
Atom object-at(k-m9, k-p3)
NegatedAtom object-at(k-m9, k-p3)
end_variable
begin_variable
var187
-1
2
Atom object-at(k-p1, k-p9)
NegatedAtom object-at(k-p1, k-p9)
end_variable
begin_variable
var188
-1
2
Atom object-at(k-p0, k-p9)
NegatedAtom object-at(k-p0, k-p9)
end_variable
begin_variable
var189
-1
2
Atom object-at(k-p3, k-m9)
NegatedAtom object-at(k-p3, k-m9)
end_variable
begin_variable
var190
-1
2
Atom object-at(k-p4, k-p8)
NegatedAtom object-at(k-p4, k-p8)
end_variable
begin_variable
var191
-1
2
Atom object-at(k-p5, k-m8)
NegatedAtom object-at(k-p5, k-m8)
end_variable
begin_variable
var192
-1
2
Atom object-at(k-p7, k-m6)
NegatedAtom object-at(k-p7, k-m6)
end_variable
begin_variable
var193
-1
2
Atom object-at(k-p6, k-m7)
NegatedAtom object-at(k-p6, k-m7)
end_variable
begin_variable
var194
-1
2
Atom object-at(k-p8, k-p4)
NegatedAtom object-at(k-p8, k-p4)
end_variable
begin_variable
var195
-1
2
Atom object-at(k-p8, k-m4)
NegatedAtom object-at(k-p8, k-m4)
end_variable
begin_variable
var196
-1
2
Atom object-at(k-p9, k-m1)
NegatedAtom object-at(k-p9, k-m1)
end_variable
begin_variable
var197
-1
2
Atom object-at(k-p9, k-p1)
NegatedAtom object-at(k-p9, k-p1)
end_variable
begin_variable
var198
-1
2
Atom object-at(k-p9, k-p0)
NegatedAtom object-at(k-p9, k-p0)
end_variable
begin_variable
var199
-1
2
Atom object-at(k-m2, k-m9)
NegatedAtom object-at(k-m2, k-m9)
end_variable
begin_variable
var200
-1
2
Atom object-at(k-m4, k-m8)
NegatedAtom object-at(k-m4, k-m8)
end_variable
begin_variable
var201
-1
2
Atom object-at(k-m6, k-m7)
NegatedAtom object-at(k-m6, k-m7)
end_variable
begin_variable
var202
-1
2
Atom object-at(k-m7, k-m6)
NegatedAtom object-at(k-m7, k-m6)
end_variable
begin_variable
var203
-1
2
Atom object-at(k-m3, k-p8)
NegatedAtom object-at(k-m3, k-p8)
end_variable
begin_variable
var204
-1
2
Atom object-at(k-m5, k-p7)
NegatedAtom object-at(k-m5, k-p7)
end_variable
begin_variable
var205
-1
2
Atom object-at(k-m8, k-m4)
NegatedAtom object-at(k-m8, k-m4)
end_variable
begin_variable
var206
-1
2
Atom object-at(k-m9, k-m2)
NegatedAtom object-at(k-m9, k-m2)
end_variable
begin_variable
var207
-1
2
Atom object-at(k-m8, k-p4)
NegatedAtom object-at(k-m8, k-p4)
end_variable
begin_variable
var208
-1
2
Atom object-at(k-m9, k-p2)
NegatedAtom object-at(k-m9, k-p2)
end_variable
begin_variable
var209
-1
2
Atom object-at(k-p2, k-m9)
NegatedAtom object-at(k-p2, k-m9)
end_variable
begin_variable
var210
-1
2
Atom object-at(k-p3, k-p8)
NegatedAtom object-at(k-p3, k-p8)
end_variable
begin_variable
var211
-1
2
Atom object-at(k-p5, k-p7)
NegatedAtom object-at(k-p5, k-p7)
end_variable
begin_variable
var212
-1
2
Atom object-at(k-p4, k-m8)
NegatedAtom object-at(k-p4, k-m8)
end_variable
begin_variable
var213
-1
2
Atom object-at(k-p7, k-p5)
NegatedAtom object-at(k-p7, k-p5)
end_variable
begin_variable
var214
-1
2
Atom object-at(k-p6, k-p6)
NegatedAtom object-at(k-p6, k-p6)
end_variable
begin_variable
var215
-1
2
Atom object-at(k-p8, k-p3)
NegatedAtom object-at(k-p8, k-p3)
end_variable
begin_variable
var216
-1
2
Atom object-at(k-p7, k-m5)
NegatedAtom object-at(k-p7, k-m5)
end_variable
begin_variable
var217
-1
2
Atom object-at(k-p8, k-m3)
NegatedAtom object-at(k-p8, k-m3)
end_variable
begin_variable
var218
-1
2
Atom object-at(k-m1, k-m9)
NegatedAtom object-at(k-m1, k-m9)
end_variable
begin_variable
var219
-1
2
Atom object-at(k-m3, k-m8)
NegatedAtom object-at(k-m3, k-m8)
end_variable
begin_variable
var220
-1
2
Atom object-at(k-m5, k-m7)
NegatedAtom object-at(k-m5, k-m7)
end_variable
begin_variable
var221
-1
2
Atom object-at(k-m2, k-p8)
NegatedAtom object-at(k-m2, k-p8)
end_variable
begin_variable
var222
-1
2
Atom object-at(k-m4, k-p7)
NegatedAtom object-at(k-m4, k-p7)
end_variable
begin_variable
var223
-1
2
Atom object-at(k-m6, k-p6)
NegatedAtom object-at(k-m6, k-p6)
end_variable
begin_variable
var224
-1
2
Atom object-at(k-m7, k-p5)
NegatedAtom object-at(k-m7, k-p5)
end_variable
begin_variable
var225
-1
2
Atom object-at(k-m7, k-m5)
NegatedAtom object-at(k-m7, k-m5)
end_variable
begin_variable
var226
-1
2
Atom object-at(k-m6, k-m6)
NegatedAtom object-at(k-m6, k-m6)
end_variable
begin_variable
var227
-1
2
Atom object-at(k-m8, k-m3)
NegatedAtom object-at(k-m8, k-m3)
end_variable
begin_variable
var228
-1
2
Atom object-at(k-m9, k-m1)
NegatedAtom object-at(k-m9, k-m1)
end_variable
begin_variable
var229
-1
2
Atom object-at(k-m8, k-p3)
NegatedAtom object-at(k-m8, k-p3)
end_variable
begin_variable
var230
-1
2
Atom object-at(k-m9, k-p1)
NegatedAtom object-at(k-m9, k-p1)
end_variable
begin_variable
var231
-1
2
Atom object-at(k-m9, k-p0)
NegatedAtom object-at(k-m9, k-p0)
end_variable
begin_variable
var232
-1
2
Atom object-at(k-p1, k-m9)
NegatedAtom object-at(k-p1, k-m9)
end_variable
begin_variable
var233
-1
2
Atom object-at(k-p0, k-m9)
NegatedAtom object-at(k-p0, k-m9)
end_variable
begin_variable
var234
-1
2
Atom object-at(k-p2, k-p8)
NegatedAtom object-at(k-p2, k-p8)
end_variable
begin_variable
var235
-1
2
Atom object-at(k-p4, k-p7)
NegatedAtom object-at(k-p4, k-p7)
end_variable
begin_variable
var236
-1
2
Atom object-at(k-p3, k-m8)
NegatedAtom object-at(k-p3, k-m8)
end_variable
begin_variable
var237
-1
2
Atom object-at(k-p5, k-m7)
NegatedAtom object-at(k-p5, k-m7)
end_variable
begin_variable
var238
-1
2
Atom object-at(k-p6, k-m6)
NegatedAtom object-at(k-p6, k-m6)
end_variable
begin_variable
var239
-1
2
Atom object-at(k-p7, k-p4)
NegatedAtom object-at(k-p7, k-p4)
end_variable
begin_variable
var240
-1
2
Atom object-at(k-p8, k-p2)
NegatedAtom object-at(k-p8, k-p2)
end_variable
begin_variable
var241
-1
2
Atom object-at(k-p7, k-m4)
NegatedAtom object-at(k-p7, k-m4)
end_variable
begin_variable
var242
-1
2
Atom object-at(k-p8, k-m2)
NegatedAtom object-at(k-p8, k-m2)
end_variable
begin_variable
var243
-1
2
Atom object-at(k-m2, k-m8)
NegatedAtom object-at(k-m2, k-m8)
end_variable
begin_variable
var244
-1
2
Atom object-at(k-m4, k-m7)
NegatedAtom object-at(k-m4, k-m7)
end_variable
begin_variable
var245
-1
2
Atom object-at(k-m1, k-p8)
NegatedAtom object-at(k-m1, k-p8)
end_variable
begin_variable
var246
-1
2
Atom object-at(k-m3, k-p7)
NegatedAtom object-at(k-m3, k-p7)
end_variable
begin_variable
var247
-1
2
Atom object-at(k-m5, k-p6)
NegatedAtom object-at(k-m5, k-p6)
end_variable
begin_variable
var248
-1
2
Atom object-at(k-m7, k-m4)
NegatedAtom object-at(k-m7, k-m4)
end_variable
begin_variable
var249
-1
2
Atom object-at(k-m8, k-m2)
NegatedAtom object-at(k-m8, k-m2)
end_variable
begin_variable
var250
-1
2
Atom object-at(k-m7, k-p4)
NegatedAtom object-at(k-m7, k-p4)
end_variable
begin_variable
var251
-1
2
Atom object-at(k-m6, k-p5)
NegatedAtom object-at(k-m6, k-p5)
end_variable
begin_variable
var252
-1
2
Atom object-at(k-m8, k-p2)
NegatedAtom object-at(k-m8, k-p2)
end_variable
begin_variable
var253
-1
2
Atom object-at(k-p1, k-p8)
NegatedAtom object-at(k-p1, k-p8)
end_variable
begin_variable
var254
-1
2
Atom object-at(k-p0, k-p8)
NegatedAtom object-at(k-p0, k-p8)
end_variable
begin_variable
var255
-1
2
Atom object-at(k-p3, k-p7)
NegatedAtom object-at(k-p3, k-p7)
end_variable
begin_variable
var256
-1
2
Atom object-at(k-p5, k-p6)
NegatedAtom object-at(k-p5, k-p6)
end_variable
begin_variable
var257
-1
2
Atom object-at(k-p6, k-p5)
NegatedAtom object-at(k-p6, k-p5)
end_variable
begin_variable
var258
-1
2
Atom object-at(k-p2, k-m8)
NegatedAtom object-at(k-p2, k-m8)
end_variable
begin_variable
var259
-1
2
Atom object-at(k-p4, k-m7)
NegatedAtom object-at(k-p4, k-m7)
end_variable
begin_variable
var260
-1
2
Atom object-at(k-p7, k-p3)
NegatedAtom object-at(k-p7, k-p3)
end_variable
begin_variable
var261
-1
2
Atom object-at(k-p8, k-p1)
NegatedAtom object-at(k-p8, k-p1)
end_variable
begin_variable
var262
-1
2
Atom object-at(k-p6, k-m5)
NegatedAtom object-at(k-p6, k-m5)
end_variable
begin_variable
var263
-1
2
Atom object-at(k-p5, k-m6)
NegatedAtom object-at(k-p5, k-m6)
end_variable
begin_variable
var264
-1
2
Atom object-at(k-p7, k-m3)
NegatedAtom object-at(k-p7, k-m3)
end_variable
begin_variable
var265
-1
2
Atom object-at(k-p8, k-m1)
NegatedAtom object-at(k-p8, k-m1)
end_variable
begin_variable
var266
-1
2
Atom object-at(k-p8, k-p0)
NegatedAtom object-at(k-p8, k-p0)
end_variable
begin_variable
var267
-1
2
Atom object-at(k-m1, k-m8)
NegatedAtom object-at(k-m1, k-m8)
end_variable
begin_variable
var268
-1
2
Atom object-at(k-m3, k-m7)
NegatedAtom object-at(k-m3, k-m7)
end_variable
begin_variable
var269
-1
2
Atom object-at(k-m5, k-m6)
NegatedAtom object-at(k-m5, k-m6)
end_variable
begin_variable
var270
-1
2
Atom object-at(k-m6, k-m5)
NegatedAtom object-at(k-m6, k-m5)
end_variable
begin_variable
var271
-1
2
Atom object-at(k-m2, k-p7)
NegatedAtom object-at(k-m2, k-p7)
end_variable
begin_variable
var272
-1
2
Atom object-at(k-m4, k-p6)
NegatedAtom object-at(k-m4, k-p6)
end_variable
begin_variable
var273
-1
2
Atom object-at(k-m7, k-m3)
NegatedAtom object-at(k-m7, k-m3)
end_variable
begin_variable
var274
-1
2
Atom object-at(k-m8, k-m1)
NegatedAtom object-at(k-m8, k-m1)
end_variable
begin_variable
var275
-1
2
Atom object-at(k-m7, k-p3)
NegatedAtom object-at(k-m7, k-p3)
end_variable
begin_variable
var276
-1
2
Atom object-at(k-m8, k-p1)
NegatedAtom object-at(k-m8, k-p1)
end_variable
begin_variable
var277
-1
2
Atom object-at(k-m8, k-p0)
NegatedAtom object-at(k-m8, k-p0)
end_variable
begin_variable
var278
-1
2
Atom object-at(k-p2, k-p7)
NegatedAtom object-at(k-p2, k-p7)
end_variable
begin_variable
var279
-1
2
Atom object-at(k-p4, k-p6)
NegatedAtom object-at(k-p4, k-p6)
end_variable
begin_variable
var280
-1
2
Atom object-at(k-p1, k-m8)
NegatedAtom object-at(k-p1, k-m8)
end_variable
begin_variable
var281
-1
2
Atom object-at(k-p0, k-m8)
NegatedAtom object-at(k-p0, k-m8)
end_variable
begin_variable
var282
-1
2
Atom object-at(k-p3, k-m7)
NegatedAtom object-at(k-p3, k-m7)
end_variable
begin_variable
var283
-1
2
Atom object-at(k-p6, k-p4)
NegatedAtom object-at(k-p6, k-p4)
end_variable
begin_variable
var284
-1
2
Atom object-at(k-p5, k-p5)
NegatedAtom object-at(k-p5, k-p5)
end_variable
begin_variable
var285
-1
2
Atom object-at(k-p7, k-p2)
NegatedAtom object-at(k-p7, k-p2)
end_variable
begin_variable
var286
-1
2
Atom object-at(k-p6, k-m4)
NegatedAtom object-at(k-p6, k-m4)
end_variable
begin_variable
var287
-1
2
Atom object-at(k-p7, k-m2)
NegatedAtom object-at(k-p7, k-m2)
end_variable
begin_variable
var288
-1
2
Atom object-at(k-m2, k-m7)
NegatedAtom object-at(k-m2, k-m7)
end_variable
begin_variable
var289
-1
2
Atom object-at(k-m4, k-m6)
NegatedAtom object-at(k-m4, k-m6)
end_variable
begin_variable
var290
-1
2
Atom object-at(k-m1, k-p7)
NegatedAtom object-at(k-m1, k-p7)
end_variable
begin_variable
var291
-1
2
Atom object-at(k-m3, k-p6)
NegatedAtom object-at(k-m3, k-p6)
end_variable
begin_variable
var292
-1
2
Atom object-at(k-m5, k-p5)
NegatedAtom object-at(k-m5, k-p5)
end_variable
begin_variable
var293
-1
2
Atom object-at(k-m6, k-p4)
NegatedAtom object-at(k-m6, k-p4)
end_variable
begin_variable
var294
-1
2
Atom object-at(k-m6, k-m4)
NegatedAtom object-at(k-m6, k-m4)
end_variable
begin_variable
var295
-1
2
Atom object-at(k-m5, k-m5)
NegatedAtom object-at(k-m5, k-m5)
end_variable
begin_variable
var296
-1
2
Atom object-at(k-m7, k-m2)
NegatedAtom object-at(k-m7, k-m2)
end_variable
begin_variable
var297
-1
2
Atom object-at(k-m7, k-p2)
NegatedAtom object-at(k-m7, k-p2)
end_variable
begin_variable
var298
-1
2
Atom object-at(k-p1, k-p7)
NegatedAtom object-at(k-p1, k-p7)
end_variable
begin_variable
var299
-1
2
Atom object-at(k-p0, k-p7)
NegatedAtom object-at(k-p0, k-p7)
end_variable
begin_variable
var300
-1
2
Atom object-at(k-p3, k-p6)
NegatedAtom object-at(k-p3, k-p6)
end_variable
begin_variable
var301
-1
2
Atom object-at(k-p2, k-m7)
NegatedAtom object-at(k-p2, k-m7)
end_variable
begin_variable
var302
-1
2
Atom object-at(k-p4, k-m6)
NegatedAtom object-at(k-p4, k-m6)
end_variable
begin_variable
var303
-1
2
Atom object-at(k-p5, k-m5)
NegatedAtom object-at(k-p5, k-m5)
end_variable
begin_variable
var304
-1
2
Atom object-at(k-p6, k-p3)
NegatedAtom object-at(k-p6, k-p3)
end_variable
begin_variable
var305
-1
2
Atom object-at(k-p7, k-p1)
NegatedAtom object-at(k-p7, k-p1)
end_variable
begin_variable
var306
-1
2
Atom object-at(k-p6, k-m3)
NegatedAtom object-at(k-p6, k-m3)
end_variable
begin_variable
var307
-1
2
Atom object-at(k-p7, k-m1)
NegatedAtom object-at(k-p7, k-m1)
end_variable
begin_variable
var308
-1
2
Atom object-at(k-p7, k-p0)
NegatedAtom object-at(k-p7, k-p0)
end_variable
begin_variable
var309
-1
2
Atom object-at(k-m1, k-m7)
NegatedAtom object-at(k-m1, k-m7)
end_variable
begin_variable
var310
-1
2
Atom object-at(k-m3, k-m6)
NegatedAtom object-at(k-m3, k-m6)
end_variable
begin_variable
var311
-1
2
Atom object-at(k-m2, k-p6)
NegatedAtom object-at(k-m2, k-p6)
end_variable
begin_variable
var312
-1
2
Atom object-at(k-m4, k-p5)
NegatedAtom object-at(k-m4, k-p5)
end_variable
begin_variable
var313
-1
2
Atom object-at(k-m6, k-m3)
NegatedAtom object-at(k-m6, k-m3)
end_variable
begin_variable
var314
-1
2
Atom object-at(k-m7, k-m1)
NegatedAtom object-at(k-m7, k-m1)
end_variable
begin_variable
var315
-1
2
Atom object-at(k-m6, k-p3)
NegatedAtom object-at(k-m6, k-p3)
end_variable
begin_variable
var316
-1
2
Atom object-at(k-m5, k-p4)
NegatedAtom object-at(k-m5, k-p4)
end_variable
begin_variable
var317
-1
2
Atom object-at(k-m7, k-p1)
NegatedAtom object-at(k-m7, k-p1)
end_variable
begin_variable
var318
-1
2
Atom object-at(k-m7, k-p0)
NegatedAtom object-at(k-m7, k-p0)
end_variable
begin_variable
var319
-1
2
Atom object-at(k-p2, k-p6)
NegatedAtom object-at(k-p2, k-p6)
end_variable
begin_variable
var320
-1
2
Atom object-at(k-p4, k-p5)
NegatedAtom object-at(k-p4, k-p5)
end_variable
begin_variable
var321
-1
2
Atom object-at(k-p5, k-p4)
NegatedAtom object-at(k-p5, k-p4)
end_variable
begin_variable
var322
-1
2
Atom object-at(k-p1, k-m7)
NegatedAtom object-at(k-p1, k-m7)
end_variable
begin_variable
var323
-1
2
Atom object-at(k-p0, k-m7)
NegatedAtom object-at(k-p0, k-m7)
end_variable
begin_variable
var324
-1
2
Atom object-at(k-p3, k-m6)
NegatedAtom object-at(k-p3, k-m6)
end_variable
begin_variable
var325
-1
2
Atom object-at(k-p6, k-p2)
NegatedAtom object-at(k-p6, k-p2)
end_variable
begin_variable
var326
-1
2
Atom object-at(k-p5, k-m4)
NegatedAtom object-at(k-p5, k-m4)
end_variable
begin_variable
var327
-1
2
Atom object-at(k-p4, k-m5)
NegatedAtom object-at(k-p4, k-m5)
end_variable
begin_variable
var328
-1
2
Atom object-at(k-p6, k-m2)
NegatedAtom object-at(k-p6, k-m2)
end_variable
begin_variable
var329
-1
2
Atom object-at(k-m2, k-m6)
NegatedAtom object-at(k-m2, k-m6)
end_variable
begin_variable
var330
-1
2
Atom object-at(k-m4, k-m5)
NegatedAtom object-at(k-m4, k-m5)
end_variable
begin_variable
var331
-1
2
Atom object-at(k-m5, k-m4)
NegatedAtom object-at(k-m5, k-m4)
end_variable
begin_variable
var332
-1
2
Atom object-at(k-m1, k-p6)
NegatedAtom object-at(k-m1, k-p6)
end_variable
begin_variable
var333
-1
2
Atom object-at(k-m3, k-p5)
NegatedAtom object-at(k-m3, k-p5)
end_variable
begin_variable
var334
-1
2
Atom object-at(k-m6, k-m2)
NegatedAtom object-at(k-m6, k-m2)
end_variable
begin_variable
var335
-1
2
Atom object-at(k-m6, k-p2)
NegatedAtom object-at(k-m6, k-p2)
end_variable
begin_variable
var336
-1
2
Atom object-at(k-p1, k-p6)
NegatedAtom object-at(k-p1, k-p6)
end_variable
begin_variable
var337
-1
2
Atom object-at(k-p0, k-p6)
NegatedAtom object-at(k-p0, k-p6)
end_variable
begin_variable
var338
-1
2
Atom object-at(k-p3, k-p5)
NegatedAtom object-at(k-p3, k-p5)
end_variable
begin_variable
var339
-1
2
Atom object-at(k-p2, k-m6)
NegatedAtom object-at(k-p2, k-m6)
end_variable
begin_variable
var340
-1
2
Atom object-at(k-p5, k-p3)
NegatedAtom object-at(k-p5, k-p3)
end_variable
begin_variable
var341
-1
2
Atom object-at(k-p4, k-p4)
NegatedAtom object-at(k-p4, k-p4)
end_variable
begin_variable
var342
-1
2
Atom object-at(k-p6, k-p1)
NegatedAtom object-at(k-p6, k-p1)
end_variable
begin_variable
var343
-1
2
Atom object-at(k-p5, k-m3)
NegatedAtom object-at(k-p5, k-m3)
end_variable
begin_variable
var344
-1
2
Atom object-at(k-p6, k-m1)
NegatedAtom object-at(k-p6, k-m1)
end_variable
begin_variable
var345
-1
2
Atom object-at(k-p6, k-p0)
NegatedAtom object-at(k-p6, k-p0)
end_variable
begin_variable
var346
-1
2
Atom object-at(k-m1, k-m6)
NegatedAtom object-at(k-m1, k-m6)
end_variable
begin_variable
var347
-1
2
Atom object-at(k-m3, k-m5)
NegatedAtom object-at(k-m3, k-m5)
end_variable
begin_variable
var348
-1
2
Atom object-at(k-m2, k-p5)
NegatedAtom object-at(k-m2, k-p5)
end_variable
begin_variable
var349
-1
2
Atom object-at(k-m4, k-p4)
NegatedAtom object-at(k-m4, k-p4)
end_variable
begin_variable
var350
-1
2
Atom object-at(k-m5, k-p3)
NegatedAtom object-at(k-m5, k-p3)
end_variable
begin_variable
var351
-1
2
Atom object-at(k-m5, k-m3)
NegatedAtom object-at(k-m5, k-m3)
end_variable
begin_variable
var352
-1
2
Atom object-at(k-m4, k-m4)
NegatedAtom object-at(k-m4, k-m4)
end_variable
begin_variable
var353
-1
2
Atom object-at(k-m6, k-m1)
NegatedAtom object-at(k-m6, k-m1)
end_variable
begin_variable
var354
-1
2
Atom object-at(k-m6, k-p1)
NegatedAtom object-at(k-m6, k-p1)
end_variable
begin_variable
var355
-1
2
Atom object-at(k-m6, k-p0)
NegatedAtom object-at(k-m6, k-p0)
end_variable
begin_variable
var356
-1
2
Atom object-at(k-p2, k-p5)
NegatedAtom object-at(k-p2, k-p5)
end_variable
begin_variable
var357
-1
2
Atom object-at(k-p1, k-m6)
NegatedAtom object-at(k-p1, k-m6)
end_variable
begin_variable
var358
-1
2
Atom object-at(k-p0, k-m6)
NegatedAtom object-at(k-p0, k-m6)
end_variable
begin_variable
var359
-1
2
Atom object-at(k-p3, k-m5)
NegatedAtom object-at(k-p3, k-m5)
end_variable
begin_variable
var360
-1
2
Atom object-at(k-p4, k-m4)
NegatedAtom object-at(k-p4, k-m4)
end_variable
begin_variable
var361
-1
2
Atom object-at(k-p5, k-p2)
NegatedAtom object-at(k-p5, k-p2)
end_variable
begin_variable
var362
-1
2
Atom object-at(k-p5, k-m2)
NegatedAtom object-at(k-p5, k-m2)
end_variable
begin_variable
var363
-1
2
Atom object-at(k-m2, k-m5)
NegatedAtom object-at(k-m2, k-m5)
end_variable
begin_variable
var364
-1
2
Atom object-at(k-m1, k-p5)
NegatedAtom object-at(k-m1, k-p5)
end_variable
begin_variable
var365
-1
2
Atom object-at(k-m3, k-p4)
NegatedAtom object-at(k-m3, k-p4)
end_variable
begin_variable
var366
-1
2
Atom object-at(k-m5, k-m2)
NegatedAtom object-at(k-m5, k-m2)
end_variable
begin_variable
var367
-1
2
Atom object-at(k-m5, k-p2)
NegatedAtom object-at(k-m5, k-p2)
end_variable
begin_variable
var368
-1
2
Atom object-at(k-m4, k-p3)
NegatedAtom object-at(k-m4, k-p3)
end_variable
begin_variable
var369
-1
2
Atom object-at(k-p1, k-p5)
NegatedAtom object-at(k-p1, k-p5)
end_variable
begin_variable
var370
-1
2
Atom object-at(k-p0, k-p5)
NegatedAtom object-at(k-p0, k-p5)
end_variable
begin_variable
var371
-1
2
Atom object-at(k-p3, k-p4)
NegatedAtom object-at(k-p3, k-p4)
end_variable
begin_variable
var372
-1
2
Atom object-at(k-p4, k-p3)
NegatedAtom object-at(k-p4, k-p3)
end_variable
begin_variable
var373
-1
2
Atom object-at(k-p2, k-m5)
NegatedAtom object-at(k-p2, k-m5)
end_variable
begin_variable
var374
-1
2
Atom object-at(k-p5, k-p1)
NegatedAtom object-at(k-p5, k-p1)
end_variable
begin_variable
var375
-1
2
Atom object-at(k-p4, k-m3)
NegatedAtom object-at(k-p4, k-m3)
end_variable
begin_variable
var376
-1
2
Atom object-at(k-p3, k-m4)
NegatedAtom object-at(k-p3, k-m4)
end_variable
begin_variable
var377
-1
2
Atom object-at(k-p5, k-m1)
NegatedAtom object-at(k-p5, k-m1)
end_variable
begin_variable
var378
-1
2
Atom object-at(k-p5, k-p0)
NegatedAtom object-at(k-p5, k-p0)
end_variable
begin_variable
var379
-1
2
Atom object-at(k-m1, k-m5)
NegatedAtom object-at(k-m1, k-m5)
end_variable
begin_variable
var380
-1
2
Atom object-at(k-m3, k-m4)
NegatedAtom object-at(k-m3, k-m4)
end_variable
begin_variable
var381
-1
2
Atom object-at(k-m4, k-m3)
NegatedAtom object-at(k-m4, k-m3)
end_variable
begin_variable
var382
-1
2
Atom object-at(k-m2, k-p4)
NegatedAtom object-at(k-m2, k-p4)
end_variable
begin_variable
var383
-1
2
Atom object-at(k-m5, k-m1)
NegatedAtom object-at(k-m5, k-m1)
end_variable
begin_variable
var384
-1
2
Atom object-at(k-m5, k-p1)
NegatedAtom object-at(k-m5, k-p1)
end_variable
begin_variable
var385
-1
2
Atom object-at(k-m5, k-p0)
NegatedAtom object-at(k-m5, k-p0)
end_variable
begin_variable
var386
-1
2
Atom object-at(k-p2, k-p4)
NegatedAtom object-at(k-p2, k-p4)
end_variable
begin_variable
var387
-1
2
Atom object-at(k-p1, k-m5)
NegatedAtom object-at(k-p1, k-m5)
end_variable
begin_variable
var388
-1
2
Atom object-at(k-p0, k-m5)
NegatedAtom object-at(k-p0, k-m5)
end_variable
begin_variable
var389
-1
2
Atom object-at(k-p4, k-p2)
NegatedAtom object-at(k-p4, k-p2)
end_variable
begin_variable
var390
-1
2
Atom object-at(k-p3, k-p3)
NegatedAtom object-at(k-p3, k-p3)
end_variable
begin_variable
var391
-1
2
Atom object-at(k-p4, k-m2)
NegatedAtom object-at(k-p4, k-m2)
end_variable
begin_variable
var392
-1
2
Atom object-at(k-m2, k-m4)
NegatedAtom object-at(k-m2, k-m4)
end_variable
begin_variable
var393
-1
2
Atom object-at(k-m1, k-p4)
NegatedAtom object-at(k-m1, k-p4)
end_variable
begin_variable
var394
-1
2
Atom object-at(k-m3, k-p3)
NegatedAtom object-at(k-m3, k-p3)
end_variable
begin_variable
var395
-1
2
Atom object-at(k-m4, k-p2)
NegatedAtom object-at(k-m4, k-p2)
end_variable
begin_variable
var396
-1
2
Atom object-at(k-m4, k-m2)
NegatedAtom object-at(k-m4, k-m2)
end_variable
begin_variable
var397
-1
2
Atom object-at(k-m3, k-m3)
NegatedAtom object-at(k-m3, k-m3)
end_variable
begin_variable
var398
-1
2
Atom object-at(k-p1, k-p4)
NegatedAtom object-at(k-p1, k-p4)
end_variable
begin_variable
var399
-1
2
Atom object-at(k-p0, k-p4)
NegatedAtom object-at(k-p0, k-p4)
end_variable
begin_variable
var400
-1
2
Atom object-at(k-p2, k-m4)
NegatedAtom object-at(k-p2, k-m4)
end_variable
begin_variable
var401
-1
2
Atom object-at(k-p3, k-m3)
NegatedAtom object-at(k-p3, k-m3)
end_variable
begin_variable
var402
-1
2
Atom object-at(k-p4, k-p1)
NegatedAtom object-at(k-p4, k-p1)
end_variable
begin_variable
var403
-1
2
Atom object-at(k-p4, k-m1)
NegatedAtom object-at(k-p4, k-m1)
end_variable
begin_variable
var404
-1
2
Atom object-at(k-p4, k-p0)
NegatedAtom object-at(k-p4, k-p0)
end_variable
begin_variable
var405
-1
2
Atom object-at(k-m1, k-m4)
NegatedAtom object-at(k-m1, k-m4)
end_variable
begin_variable
var406
-1
2
Atom object-at(k-m2, k-p3)
NegatedAtom object-at(k-m2, k-p3)
end_variable
begin_variable
var407
-1
2
Atom object-at(k-m4, k-p1)
NegatedAtom object-at(k-m4, k-p1)
end_variable
begin_variable
var408
-1
2
Atom object-at(k-m3, k-p2)
NegatedAtom object-at(k-m3, k-p2)
end_variable
begin_variable
var409
-1
2
Atom object-at(k-m4, k-m1)
NegatedAtom object-at(k-m4, k-m1)
end_variable
begin_variable
var410
-1
2
Atom object-at(k-m4, k-p0)
NegatedAtom object-at(k-m4, k-p0)
end_variable
begin_variable
var411
-1
2
Atom object-at(k-p2, k-p3)
NegatedAtom object-at(k-p2, k-p3)
end_variable
begin_variable
var412
-1
2
Atom object-at(k-p3, k-p2)
NegatedAtom object-at(k-p3, k-p2)
end_variable
begin_variable
var413
-1
2
Atom object-at(k-p1, k-m4)
NegatedAtom object-at(k-p1, k-m4)
end_variable
begin_variable
var414
-1
2
Atom object-at(k-p0, k-m4)
NegatedAtom object-at(k-p0, k-m4)
end_variable
begin_variable
var415
-1
2
Atom object-at(k-p3, k-m2)
NegatedAtom object-at(k-p3, k-m2)
end_variable
begin_variable
var416
-1
2
Atom object-at(k-p2, k-m3)
NegatedAtom object-at(k-p2, k-m3)
end_variable
begin_variable
var417
-1
2
Atom object-at(k-m2, k-m3)
NegatedAtom object-at(k-m2, k-m3)
end_variable
begin_variable
var418
-1
2
Atom object-at(k-m3, k-m2)
NegatedAtom object-at(k-m3, k-m2)
end_variable
begin_variable
var419
-1
2
Atom object-at(k-m1, k-p3)
NegatedAtom object-at(k-m1, k-p3)
end_variable
begin_variable
var420
-1
2
Atom object-at(k-m3, k-p1)
NegatedAtom object-at(k-m3, k-p1)
end_variable
begin_variable
var421
-1
2
Atom object-at(k-m2, k-p2)
NegatedAtom object-at(k-m2, k-p2)
end_variable
begin_variable
var422
-1
2
Atom object-at(k-p1, k-p3)
NegatedAtom object-at(k-p1, k-p3)
end_variable
begin_variable
var423
-1
2
Atom object-at(k-p0, k-p3)
NegatedAtom object-at(k-p0, k-p3)
end_variable
begin_variable
var424
-1
2
Atom object-at(k-p3, k-p1)
NegatedAtom object-at(k-p3, k-p1)
end_variable
begin_variable
var425
-1
2
Atom object-at(k-p2, k-p2)
NegatedAtom object-at(k-p2, k-p2)
end_variable
begin_variable
var426
-1
2
Atom object-at(k-p3, k-m1)
NegatedAtom object-at(k-p3, k-m1)
end_variable
begin_variable
var427
-1
2
Atom object-at(k-p3, k-p0)
NegatedAtom object-at(k-p3, k-p0)
end_variable
begin_variable
var428
-1
2
Atom object-at(k-p1, k-m3)
NegatedAtom object-at(k-p1, k-m3)
end_variable
begin_variable
var429
-1
2
Atom object-at(k-p2, k-m2)
NegatedAtom object-at(k-p2, k-m2)
end_variable
begin_variable
var430
-1
2
Atom object-at(k-m1, k-m3)
NegatedAtom object-at(k-m1, k-m3)
end_variable
begin_variable
var431
-1
2
Atom object-at(k-p0, k-m3)
NegatedAtom object-at(k-p0, k-m3)
end_variable
begin_variable
var432
-1
2
Atom object-at(k-m3, k-m1)
NegatedAtom object-at(k-m3, k-m1)
end_variable
begin_variable
var433
-1
2
Atom object-at(k-m2, k-m2)
NegatedAtom object-at(k-m2, k-m2)
end_variable
begin_variable
var434
-1
2
Atom object-at(k-m3, k-p0)
NegatedAtom object-at(k-m3, k-p0)
end_variable
begin_variable
var435
-1
2
Atom object-at(k-m1, k-p2)
NegatedAtom object-at(k-m1, k-p2)
end_variable
begin_variable
var436
-1
2
Atom object-at(k-m2, k-p1)
NegatedAtom object-at(k-m2, k-p1)
end_variable
begin_variable
var437
-1
2
Atom object-at(k-p1, k-p2)
NegatedAtom object-at(k-p1, k-p2)
end_variable
begin_variable
var438
-1
2
Atom object-at(k-p0, k-p2)
NegatedAtom object-at(k-p0, k-p2)
end_variable
begin_variable
var439
-1
2
Atom object-at(k-p2, k-p1)
NegatedAtom object-at(k-p2, k-p1)
end_variable
begin_variable
var440
-1
2
Atom object-at(k-p2, k-m1)
NegatedAtom object-at(k-p2, k-m1)
end_variable
begin_variable
var441
-1
2
Atom object-at(k-p1, k-m2)
NegatedAtom object-at(k-p1, k-m2)
end_variable
begin_variable
var442
-1
2
Atom object-at(k-p2, k-p0)
NegatedAtom object-at(k-p2, k-p0)
end_variable
begin_variable
var443
-1
2
Atom object-at(k-p1, k-p1)
NegatedAtom object-at(k-p1, k-p1)
end_variable
begin_variable
var444
-1
2
Atom object-at(k-m1, k-m2)
NegatedAtom object-at(k-m1, k-m2)
end_variable
begin_variable
var445
-1
2
Atom object-at(k-m2, k-m1)
NegatedAtom object-at(k-m2, k-m1)
end_variable
begin_variable
var446
-1
2
Atom object-at(k-p0, k-m2)
NegatedAtom object-at(k-p0, k-m2)
end_variable
begin_variable
var447
-1
2
Atom object-at(k-m2, k-p0)
NegatedAtom object-at(k-m2, k-p0)
end_variable
begin_variable
var448
-1
2
Atom object-at(k-p1, k-m1)
NegatedAtom object-at(k-p1, k-m1)
end_variable
begin_variable
var449
-1
2
Atom object-at(k-m1, k-m1)
NegatedAtom object-at(k-m1, k-m1)
end_variable
begin_variable
var450
-1
2
Atom object-at(k-m1, k-p1)
NegatedAtom object-at(k-m1, k-p1)
end_variable
begin_variable
var451
-1
2
Atom object-at(k-p1, k-p0)
NegatedAtom object-at(k-p1, k-p0)
end_variable
begin_variable
var452
-1
2
Atom object-at(k-p0, k-m1)
NegatedAtom object-at(k-p0, k-m1)
end_variable
begin_variable
var453
-1
2
Atom object-at(k-p0, k-p1)
NegatedAtom object-at(k-p0, k-p1)
end_variable
begin_variable
var454
-1
2
Atom object-at(k-m1, k-p0)
NegatedAtom object-at(k-m1, k-p0)
end_variable
begin_variable
var455
-1
2
Atom object-at(k-p0, k-p0)
NegatedAtom object-at(k-p0, k-p0)
end_variable
0
begin_state
2
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
0
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
1
end_state
begin_goal
1
455 0
end_goal
3210
begin_operator
move k-m1 k-m4 k-m1 k-m5 s6 d-p0 d-m1
1
0 6
2
0 130 0 1
0 131 -1 0
1
end_operator
begin_operator
move k-m1 k-m4 k-m2 k-m4 s4 d-m1 d-p0
1
0 4
2
0 130 0 1
0 127 -1 0
1
end_operator
begin_operator
move k-m1 k-m4 k-m2 k-m5 s5 d-m1 d-m1
1
0 5
2
0 130 0 1
0 125 -1 0
1
end_operator
begin_operator
move k-m1 k-m4 k-p0 k-m3 s1 d-p1 d-p1
1
0 1
2
0 130 0 1
0 8 -1 0
1
end_operator
begin_operator
move k-m1 k-m4 k-p0 k-m4 s0 d-p1 d-p0
1
0 0
2
0 130 0 1
0 134 -1 0
1
end_operator
begin_operator
move k-m1 k-m4 k-p0 k-m5 s7 d-p1 d-m1
1
0 7
2
0 130 0 1
0 135 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-m1 k-m4 s2 d-p0 d-p1
1
0 2
2
0 130 -1 0
0 131 0 1
1
end_operator
begin_operator
move k-m1 k-m5 k-m1 k-m6 s6 d-p0 d-m1
1
0 6
2
0 131 0 1
0 101 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-m2 k-m4 s3 d-m1 d-p1
1
0 3
2
0 131 0 1
0 127 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-m2 k-m5 s4 d-m1 d-p0
1
0 4
2
0 131 0 1
0 125 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-m2 k-m6 s5 d-m1 d-m1
1
0 5
2
0 131 0 1
0 85 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-p0 k-m4 s1 d-p1 d-p1
1
0 1
2
0 131 0 1
0 134 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-p0 k-m5 s0 d-p1 d-p0
1
0 0
2
0 131 0 1
0 135 -1 0
1
end_operator
begin_operator
move k-m1 k-m5 k-p0 k-m6 s7 d-p1 d-m1
1
0 7
2
0 131 0 1
0 113 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-m1 k-m5 s2 d-p0 d-p1
1
0 2
2
0 131 -1 0
0 101 0 1
1
end_operator
begin_operator
move k-m1 k-m6 k-m1 k-m7 s6 d-p0 d-m1
1
0 6
2
0 101 0 1
0 65 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-m2 k-m5 s3 d-m1 d-p1
1
0 3
2
0 101 0 1
0 125 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-m2 k-m6 s4 d-m1 d-p0
1
0 4
2
0 101 0 1
0 85 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-m2 k-m7 s5 d-m1 d-m1
1
0 5
2
0 101 0 1
0 45 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-p0 k-m5 s1 d-p1 d-p1
1
0 1
2
0 101 0 1
0 135 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-p0 k-m6 s0 d-p1 d-p0
1
0 0
2
0 101 0 1
0 113 -1 0
1
end_operator
begin_operator
move k-m1 k-m6 k-p0 k-m7 s7 d-p1 d-m1
1
0 7
2
0 101 0 1
0 75 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-m1 k-m6 s2 d-p0 d-p1
1
0 2
2
0 101 -1 0
0 65 0 1
1
end_operator
begin_operator
move k-m1 k-m7 k-m1 k-m8 s6 d-p0 d-m1
1
0 6
2
0 65 0 1
0 9 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-m2 k-m6 s3 d-m1 d-p1
1
0 3
2
0 65 0 1
0 85 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-m2 k-m7 s4 d-m1 d-p0
1
0 4
2
0 65 0 1
0 45 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-p0 k-m6 s1 d-p1 d-p1
1
0 1
2
0 65 0 1
0 113 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-p0 k-m7 s0 d-p1 d-p0
1
0 0
2
0 65 0 1
0 75 -1 0
1
end_operator
begin_operator
move k-m1 k-m7 k-p0 k-m8 s7 d-p1 d-m1
1
0 7
2
0 65 0 1
0 21 -1 0
1
end_operator
begin_operator
move k-m1 k-m8 k-m1 k-m7 s2 d-p0 d-p1
1
0 2
2
0 65 -1 0
0 9 0 1
1
end_operator
begin_operator
move k-m1 k-m8 k-m2 k-m7 s3 d-m1 d-p1
1
0 3
2
0 9 0 1
0 45 -1 0
1
end_operator
begin_operator
move k-m1 k-m8 k-p0 k-m7 s1 d-p1 d-p1
1
0 1
2
0 9 0 1
0 75 -1 0
1
end_operator
begin_operator
move k-m1 k-m8 k-p0 k-m8 s0 d-p1 d-p0
1
0 0
2
0 9 0 1
0 21 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-m1 k-p5 s2 d-p0 d-p1
1
0 2
2
0 162 0 1
0 163 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-m2 k-p4 s4 d-m1 d-p0
1
0 4
2
0 162 0 1
0 158 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-m2 k-p5 s3 d-m1 d-p1
1
0 3
2
0 162 0 1
0 159 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-p0 k-p3 s7 d-p1 d-m1
1
0 7
2
0 162 0 1
0 6 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-p0 k-p4 s0 d-p1 d-p0
1
0 0
2
0 162 0 1
0 171 -1 0
1
end_operator
begin_operator
move k-m1 k-p4 k-p0 k-p5 s1 d-p1 d-p1
1
0 1
2
0 162 0 1
0 172 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-m1 k-p4 s6 d-p0 d-m1
1
0 6
2
0 162 -1 0
0 163 0 1
1
end_operator
begin_operator
move k-m1 k-p5 k-m1 k-p6 s2 d-p0 d-p1
1
0 2
2
0 163 0 1
0 103 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-m2 k-p4 s5 d-m1 d-m1
1
0 5
2
0 163 0 1
0 158 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-m2 k-p5 s4 d-m1 d-p0
1
0 4
2
0 163 0 1
0 159 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-m2 k-p6 s3 d-m1 d-p1
1
0 3
2
0 163 0 1
0 88 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-p0 k-p4 s7 d-p1 d-m1
1
0 7
2
0 163 0 1
0 171 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-p0 k-p5 s0 d-p1 d-p0
1
0 0
2
0 163 0 1
0 172 -1 0
1
end_operator
begin_operator
move k-m1 k-p5 k-p0 k-p6 s1 d-p1 d-p1
1
0 1
2
0 163 0 1
0 116 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-m1 k-p5 s6 d-p0 d-m1
1
0 6
2
0 163 -1 0
0 103 0 1
1
end_operator
begin_operator
move k-m1 k-p6 k-m1 k-p7 s2 d-p0 d-p1
1
0 2
2
0 103 0 1
0 67 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-m2 k-p5 s5 d-m1 d-m1
1
0 5
2
0 103 0 1
0 159 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-m2 k-p6 s4 d-m1 d-p0
1
0 4
2
0 103 0 1
0 88 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-m2 k-p7 s3 d-m1 d-p1
1
0 3
2
0 103 0 1
0 47 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-p0 k-p5 s7 d-p1 d-m1
1
0 7
2
0 103 0 1
0 172 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-p0 k-p6 s0 d-p1 d-p0
1
0 0
2
0 103 0 1
0 116 -1 0
1
end_operator
begin_operator
move k-m1 k-p6 k-p0 k-p7 s1 d-p1 d-p1
1
0 1
2
0 103 0 1
0 78 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-m1 k-p6 s6 d-p0 d-m1
1
0 6
2
0 103 -1 0
0 67 0 1
1
end_operator
begin_operator
move k-m1 k-p7 k-m1 k-p8 s2 d-p0 d-p1
1
0 2
2
0 67 0 1
0 10 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-m2 k-p6 s5 d-m1 d-m1
1
0 5
2
0 67 0 1
0 88 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-m2 k-p7 s4 d-m1 d-p0
1
0 4
2
0 67 0 1
0 47 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-p0 k-p6 s7 d-p1 d-m1
1
0 7
2
0 67 0 1
0 116 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-p0 k-p7 s0 d-p1 d-p0
1
0 0
2
0 67 0 1
0 78 -1 0
1
end_operator
begin_operator
move k-m1 k-p7 k-p0 k-p8 s1 d-p1 d-p1
1
0 1
2
0 67 0 1
0 19 -1 0
1
end_operator
begin_operator
move k-m1 k-p8 k-m1 k-p7 s6 d-p0 d-m1
1
0 6
2
0 67 -1 0
0 10 0 1
1
end_operator
begin_operator
move k-m1 k-p8 k-m2 k-p7 s5 d-m1 d-m1
1
0 5
2
0 10 0 1
0 47 -1 0
1
end_operator
begin_operator
move k-m1 k-p8 k-p0 k-p7 s7 d-p1 d-m1
1
0 7
2
0 10 0 1
0 78 -1 0
1
end_operator
begin_operator
move k-m1 k-p8 k-p0 k-p8 s0 d-p1 d-p0
1
0 0
2
0 10 0 1
0 19 -1 0
1
end_operator
begin_operator
move k-m2 k-m2 k-m3 k-m3 s5 d-m1 d-m1
1
0 5
2
0 1 0 1
0 128 -1 0
1
end_operator
begin_operator
move k-m2 k-m4 k-m1 k-m4 s0 d-p1 d-p0
1
0 0
2
0 130 -1 0
0 127 0 1
1
end_operator
begin_operator
move k-m2 k-m4 k-m1 k-m5 s7 d-p1 d-m1
1
0 7
2
0 131 -1 0
0 127 0 1
1
end_operator
begin_operator
move k-m2 k-m4 k-m2 k-m5 s6 d-p0 d-m1
1
0 6
2
0 127 0 1
0 125 -1 0
1
end_operator
begin_operator
move k-m2 k-m4 k-m3 k-m3 s3 d-m1 d-p1
1
0 3
2
0 127 0 1
0 128 -1 0
1
end_operator
begin_operator
move k-m2 k-m4 k-m3 k-m4 s4 d-m1 d-p0
1
0 4
2
0 127 0 1
0 126 -1 0
1
end_operator
begin_operator
move k-m2 k-m4 k-m3 k-m5 s5 d-m1 d-m1
1
0 5
2
0 127 0 1
0 102 -1 0
1
end_operator
begin_operator
move k-m2 k-m5 k-m1 k-m4 s1 d-p1 d-p1
1
0 1
2
0 130 -1 0
0 125 0 1
1
end_operator
begin_operator
move k-m2 k-m5 k-m1 k-m5 s0 d-p1 d-p0
1
0 0
2
0 131 -1 0
0 125 0 1
1
end_operator
begin_operator
move k-m2 k-m5 k-m1 k-m6 s7 d-p1 d-m1
1
0 7
2
0 101 -1 0
0 125 0 1
1
end_operator
begin_operator
move k-m2 k-m5 k-m2 k-m4 s2 d-p0 d-p1
1
0 2
2
0 127 -1 0
0 125 0 1
1
end_operator
begin_operator
move k-m2 k-m5 k-m2 k-m6 s6 d-p0 d-m1
1
0 6
2
0 125 0 1
0 85 -1 0
1
end_operator
begin_operator
move k-m2 k-m5 k-m3 k-m4 s3 d-m1 d-p1
1
0 3
2
0 125 0 1
0 126 -1 0
1
end_operator
begin_operator
move k-m2 k-m5 k-m3 k-m5 s4 d-m1 d-p0
1
0 4
2
0 125 0 1
0 102 -1 0
1
end_operator
begin_operator
move k-m2 k-m5 k-m3 k-m6 s5 d-m1 d-m1
1
0 5
2
0 125 0 1
0 66 -1 0
1
end_operator
begin_operator
move k-m2 k-m6 k-m1 k-m5 s1 d-p1 d-p1
1
0 1
2
0 131 -1 0
0 85 0 1
1
end_operator
begin_operator
move k-m2 k-m6 k-m1 k-m6 s0 d-p1 d-p0
1
0 0
2
0 101 -1 0
0 85 0 1
1
end_operator
begin_operator
move k-m2 k-m6 k-m1 k-m7 s7 d-p1 d-m1
1
0 7
2
0 65 -1 0
0 85 0 1
1
end_operator
begin_operator
move k-m2 k-m6 k-m2 k-m5 s2 d-p0 d-p1
1
0 2
2
0 125 -1 0
0 85 0 1
1
end_operator
begin_operator
move k-m2 k-m6 k-m2 k-m7 s6 d-p0 d-m1
1
0 6
2
0 85 0 1
0 45 -1 0
1
end_operator
begin_operator
move k-m2 k-m6 k-m3 k-m5 s3 d-m1 d-p1
1
0 3
2
0 85 0 1
0 102 -1 0
1
end_operator
begin_operator
move k-m2 k-m6 k-m3 k-m6 s4 d-m1 d-p0
1
0 4
2
0 85 0 1
0 66 -1 0
1
end_operator
begin_operator
move k-m2 k-m6 k-m3 k-m7 s5 d-m1 d-m1
1
0 5
2
0 85 0 1
0 29 -1 0
1
end_operator
begin_operator
move k-m2 k-m7 k-m1 k-m6 s1 d-p1 d-p1
1
0 1
2
0 101 -1 0
0 45 0 1
1
end_operator
begin_operator
move k-m2 k-m7 k-m1 k-m7 s0 d-p1 d-p0
1
0 0
2
0 65 -1 0
0 45 0 1
1
end_operator
begin_operator
move k-m2 k-m7 k-m1 k-m8 s7 d-p1 d-m1
1
0 7
2
0 9 -1 0
0 45 0 1
1
end_operator
begin_operator
move k-m2 k-m7 k-m2 k-m6 s2 d-p0 d-p1
1
0 2
2
0 85 -1 0
0 45 0 1
1
end_operator
begin_operator
move k-m2 k-m7 k-m3 k-m6 s3 d-m1 d-p1
1
0 3
2
0 45 0 1
0 66 -1 0
1
end_operator
begin_operator
move k-m2 k-m7 k-m3 k-m7 s4 d-m1 d-p0
1
0 4
2
0 45 0 1
0 29 -1 0
1
end_operator
begin_operator
move k-m2 k-p2 k-m3 k-p3 s3 d-m1 d-p1
1
0 3
2
0 2 0 1
0 154 -1 0
1
end_operator
begin_operator
move k-m2 k-p4 k-m1 k-p4 s0 d-p1 d-p0
1
0 0
2
0 162 -1 0
0 158 0 1
1
end_operator
begin_operator
move k-m2 k-p4 k-m1 k-p5 s1 d-p1 d-p1
1
0 1
2
0 163 -1 0
0 158 0 1
1
end_operator
begin_operator
move k-m2 k-p4 k-m2 k-p5 s2 d-p0 d-p1
1
0 2
2
0 158 0 1
0 159 -1 0
1
end_operator
begin_operator
move k-m2 k-p4 k-m3 k-p3 s5 d-m1 d-m1
1
0 5
2
0 158 0 1
0 154 -1 0
1
end_operator
begin_operator
move k-m2 k-p4 k-m3 k-p4 s4 d-m1 d-p0
1
0 4
2
0 158 0 1
0 155 -1 0
1
end_operator
begin_operator
move k-m2 k-p4 k-m3 k-p5 s3 d-m1 d-p1
1
0 3
2
0 158 0 1
0 104 -1 0
1
end_operator
begin_operator
move k-m2 k-p5 k-m1 k-p4 s7 d-p1 d-m1
1
0 7
2
0 162 -1 0
0 159 0 1
1
end_operator
begin_operator
move k-m2 k-p5 k-m1 k-p5 s0 d-p1 d-p0
1
0 0
2
0 163 -1 0
0 159 0 1
1
end_operator
begin_operator
move k-m2 k-p5 k-m1 k-p6 s1 d-p1 d-p1
1
0 1
2
0 103 -1 0
0 159 0 1
1
end_operator
begin_operator
move k-m2 k-p5 k-m2 k-p4 s6 d-p0 d-m1
1
0 6
2
0 158 -1 0
0 159 0 1
1
end_operator
begin_operator
move k-m2 k-p5 k-m2 k-p6 s2 d-p0 d-p1
1
0 2
2
0 159 0 1
0 88 -1 0
1
end_operator
begin_operator
move k-m2 k-p5 k-m3 k-p4 s5 d-m1 d-m1
1
0 5
2
0 159 0 1
0 155 -1 0
1
end_operator
begin_operator
move k-m2 k-p5 k-m3 k-p5 s4 d-m1 d-p0
1
0 4
2
0 159 0 1
0 104 -1 0
1
end_operator
begin_operator
move k-m2 k-p5 k-m3 k-p6 s3 d-m1 d-p1
1
0 3
2
0 159 0 1
0 68 -1 0
1
end_operator
begin_operator
move k-m2 k-p6 k-m1 k-p5 s7 d-p1 d-m1
1
0 7
2
0 163 -1 0
0 88 0 1
1
end_operator
begin_operator
move k-m2 k-p6 k-m1 k-p6 s0 d-p1 d-p0
1
0 0
2
0 103 -1 0
0 88 0 1
1
end_operator
begin_operator
move k-m2 k-p6 k-m1 k-p7 s1 d-p1 d-p1
1
0 1
2
0 67 -1 0
0 88 0 1
1
end_operator
begin_operator
move k-m2 k-p6 k-m2 k-p5 s6 d-p0 d-m1
1
0 6
2
0 159 -1 0
0 88 0 1
1
end_operator
begin_operator
move k-m2 k-p6 k-m2 k-p7 s2 d-p0 d-p1
1
0 2
2
0 88 0 1
0 47 -1 0
1
end_operator
begin_operator
move k-m2 k-p6 k-m3 k-p5 s5 d-m1 d-m1
1
0 5
2
0 88 0 1
0 104 -1 0
1
end_operator
begin_operator
move k-m2 k-p6 k-m3 k-p6 s4 d-m1 d-p0
1
0 4
2
0 88 0 1
0 68 -1 0
1
end_operator
begin_operator
move k-m2 k-p6 k-m3 k-p7 s3 d-m1 d-p1
1
0 3
2
0 88 0 1
0 32 -1 0
1
end_operator
begin_operator
move k-m2 k-p7 k-m1 k-p6 s7 d-p1 d-m1
1
0 7
2
0 103 -1 0
0 47 0 1
1
end_operator
begin_operator
move k-m2 k-p7 k-m1 k-p7 s0 d-p1 d-p0
1
0 0
2
0 67 -1 0
0 47 0 1
1
end_operator
begin_operator
move k-m2 k-p7 k-m1 k-p8 s1 d-p1 d-p1
1
0 1
2
0 10 -1 0
0 47 0 1
1
end_operator
begin_operator
move k-m2 k-p7 k-m2 k-p6 s6 d-p0 d-m1
1
0 6
2
0 88 -1 0
0 47 0 1
1
end_operator
begin_operator
move k-m2 k-p7 k-m3 k-p6 s5 d-m1 d-m1
1
0 5
2
0 47 0 1
0 68 -1 0
1
end_operator
begin_operator
move k-m2 k-p7 k-m3 k-p7 s4 d-m1 d-p0
1
0 4
2
0 47 0 1
0 32 -1 0
1
end_operator
begin_operator
move k-m3 k-m3 k-m2 k-m2 s1 d-p1 d-p1
1
0 1
2
0 1 -1 0
0 128 0 1
1
end_operator
begin_operator
move k-m3 k-m3 k-m2 k-m4 s7 d-p1 d-m1
1
0 7
2
0 127 -1 0
0 128 0 1
1
end_operator
begin_operator
move k-m3 k-m3 k-m3 k-m4 s6 d-p0 d-m1
1
0 6
2
0 128 0 1
0 126 -1 0
1
end_operator
begin_operator
move k-m3 k-m3 k-m4 k-m2 s3 d-m1 d-p1
1
0 3
2
0 128 0 1
0 132 -1 0
1
end_operator
begin_operator
move k-m3 k-m3 k-m4 k-m3 s4 d-m1 d-p0
1
0 4
2
0 128 0 1
0 129 -1 0
1
end_operator
begin_operator
move k-m3 k-m3 k-m4 k-m4 s5 d-m1 d-m1
1
0 5
2
0 128 0 1
0 106 -1 0
1
end_operator
begin_operator
move k-m3 k-m4 k-m2 k-m4 s0 d-p1 d-p0
1
0 0
2
0 127 -1 0
0 126 0 1
1
end_operator
begin_operator
move k-m3 k-m4 k-m2 k-m5 s7 d-p1 d-m1
1
0 7
2
0 125 -1 0
0 126 0 1
1
end_operator
begin_operator
move k-m3 k-m4 k-m3 k-m3 s2 d-p0 d-p1
1
0 2
2
0 128 -1 0
0 126 0 1
1
end_operator
begin_operator
move k-m3 k-m4 k-m3 k-m5 s6 d-p0 d-m1
1
0 6
2
0 126 0 1
0 102 -1 0
1
end_operator
begin_operator
move k-m3 k-m4 k-m4 k-m3 s3 d-m1 d-p1
1
0 3
2
0 126 0 1
0 129 -1 0
1
end_operator
begin_operator
move k-m3 k-m4 k-m4 k-m4 s4 d-m1 d-p0
1
0 4
2
0 126 0 1
0 106 -1 0
1
end_operator
begin_operator
move k-m3 k-m4 k-m4 k-m5 s5 d-m1 d-m1
1
0 5
2
0 126 0 1
0 86 -1 0
1
end_operator
begin_operator
move k-m3 k-m5 k-m2 k-m4 s1 d-p1 d-p1
1
0 1
2
0 127 -1 0
0 102 0 1
1
end_operator
begin_operator
move k-m3 k-m5 k-m2 k-m5 s0 d-p1 d-p0
1
0 0
2
0 125 -1 0
0 102 0 1
1
end_operator
begin_operator
move k-m3 k-m5 k-m2 k-m6 s7 d-p1 d-m1
1
0 7
2
0 85 -1 0
0 102 0 1
1
end_operator
begin_operator
move k-m3 k-m5 k-m3 k-m4 s2 d-p0 d-p1
1
0 2
2
0 126 -1 0
0 102 0 1
1
end_operator
begin_operator
move k-m3 k-m5 k-m3 k-m6 s6 d-p0 d-m1
1
0 6
2
0 102 0 1
0 66 -1 0
1
end_operator
begin_operator
move k-m3 k-m5 k-m4 k-m4 s3 d-m1 d-p1
1
0 3
2
0 102 0 1
0 106 -1 0
1
end_operator
begin_operator
move k-m3 k-m5 k-m4 k-m5 s4 d-m1 d-p0
1
0 4
2
0 102 0 1
0 86 -1 0
1
end_operator
begin_operator
move k-m3 k-m5 k-m4 k-m6 s5 d-m1 d-m1
1
0 5
2
0 102 0 1
0 46 -1 0
1
end_operator
begin_operator
move k-m3 k-m6 k-m2 k-m5 s1 d-p1 d-p1
1
0 1
2
0 125 -1 0
0 66 0 1
1
end_operator
begin_operator
move k-m3 k-m6 k-m2 k-m6 s0 d-p1 d-p0
1
0 0
2
0 85 -1 0
0 66 0 1
1
end_operator
begin_operator
move k-m3 k-m6 k-m2 k-m7 s7 d-p1 d-m1
1
0 7
2
0 45 -1 0
0 66 0 1
1
end_operator
begin_operator
move k-m3 k-m6 k-m3 k-m5 s2 d-p0 d-p1
1
0 2
2
0 102 -1 0
0 66 0 1
1
end_operator
begin_operator
move k-m3 k-m6 k-m3 k-m7 s6 d-p0 d-m1
1
0 6
2
0 66 0 1
0 29 -1 0
1
end_operator
begin_operator
move k-m3 k-m6 k-m4 k-m5 s3 d-m1 d-p1
1
0 3
2
0 66 0 1
0 86 -1 0
1
end_operator
begin_operator
move k-m3 k-m6 k-m4 k-m6 s4 d-m1 d-p0
1
0 4
2
0 66 0 1
0 46 -1 0
1
end_operator
begin_operator
move k-m3 k-m6 k-m4 k-m7 s5 d-m1 d-m1
1
0 5
2
0 66 0 1
0 11 -1 0
1
end_operator
begin_operator
move k-m3 k-m7 k-m2 k-m6 s1 d-p1 d-p1
1
0 1
2
0 85 -1 0
0 29 0 1
1
end_operator
begin_operator
move k-m3 k-m7 k-m2 k-m7 s0 d-p1 d-p0
1
0 0
2
0 45 -1 0
0 29 0 1
1
end_operator
begin_operator
move k-m3 k-m7 k-m3 k-m6 s2 d-p0 d-p1
1
0 2
2
0 66 -1 0
0 29 0 1
1
end_operator
begin_operator
move k-m3 k-m7 k-m4 k-m6 s3 d-m1 d-p1
1
0 3
2
0 29 0 1
0 46 -1 0
1
end_operator
begin_operator
move k-m3 k-m7 k-m4 k-m7 s4 d-m1 d-p0
1
0 4
2
0 29 0 1
0 11 -1 0
1
end_operator
begin_operator
move k-m3 k-p0 k-m4 k-m1 s5 d-m1 d-m1
1
0 5
2
0 5 0 1
0 136 -1 0
1
end_operator
begin_operator
move k-m3 k-p0 k-m4 k-p0 s4 d-m1 d-p0
1
0 4
2
0 5 0 1
0 145 -1 0
1
end_operator
begin_operator
move k-m3 k-p0 k-m4 k-p1 s3 d-m1 d-p1
1
0 3
2
0 5 0 1
0 149 -1 0
1
end_operator
begin_operator
move k-m3 k-p3 k-m2 k-p2 s7 d-p1 d-m1
1
0 7
2
0 2 -1 0
0 154 0 1
1
end_operator
begin_operator
move k-m3 k-p3 k-m2 k-p4 s1 d-p1 d-p1
1
0 1
2
0 158 -1 0
0 154 0 1
1
end_operator
begin_operator
move k-m3 k-p3 k-m3 k-p4 s2 d-p0 d-p1
1
0 2
2
0 154 0 1
0 155 -1 0
1
end_operator
begin_operator
move k-m3 k-p3 k-m4 k-p2 s5 d-m1 d-m1
1
0 5
2
0 154 0 1
0 152 -1 0
1
end_operator
begin_operator
move k-m3 k-p3 k-m4 k-p3 s4 d-m1 d-p0
1
0 4
2
0 154 0 1
0 153 -1 0
1
end_operator
begin_operator
move k-m3 k-p3 k-m4 k-p4 s3 d-m1 d-p1
1
0 3
2
0 154 0 1
0 109 -1 0
1
end_operator
begin_operator
move k-m3 k-p4 k-m2 k-p4 s0 d-p1 d-p0
1
0 0
2
0 158 -1 0
0 155 0 1
1
end_operator
begin_operator
move k-m3 k-p4 k-m2 k-p5 s1 d-p1 d-p1
1
0 1
2
0 159 -1 0
0 155 0 1
1
end_operator
begin_operator
move k-m3 k-p4 k-m3 k-p3 s6 d-p0 d-m1
1
0 6
2
0 154 -1 0
0 155 0 1
1
end_operator
begin_operator
move k-m3 k-p4 k-m3 k-p5 s2 d-p0 d-p1
1
0 2
2
0 155 0 1
0 104 -1 0
1
end_operator
begin_operator
move k-m3 k-p4 k-m4 k-p3 s5 d-m1 d-m1
1
0 5
2
0 155 0 1
0 153 -1 0
1
end_operator
begin_operator
move k-m3 k-p4 k-m4 k-p4 s4 d-m1 d-p0
1
0 4
2
0 155 0 1
0 109 -1 0
1
end_operator
begin_operator
move k-m3 k-p4 k-m4 k-p5 s3 d-m1 d-p1
1
0 3
2
0 155 0 1
0 89 -1 0
1
end_operator
begin_operator
move k-m3 k-p5 k-m2 k-p4 s7 d-p1 d-m1
1
0 7
2
0 158 -1 0
0 104 0 1
1
end_operator
begin_operator
move k-m3 k-p5 k-m2 k-p5 s0 d-p1 d-p0
1
0 0
2
0 159 -1 0
0 104 0 1
1
end_operator
begin_operator
move k-m3 k-p5 k-m2 k-p6 s1 d-p1 d-p1
1
0 1
2
0 88 -1 0
0 104 0 1
1
end_operator
begin_operator
move k-m3 k-p5 k-m3 k-p4 s6 d-p0 d-m1
1
0 6
2
0 155 -1 0
0 104 0 1
1
end_operator
begin_operator
move k-m3 k-p5 k-m3 k-p6 s2 d-p0 d-p1
1
0 2
2
0 104 0 1
0 68 -1 0
1
end_operator
begin_operator
move k-m3 k-p5 k-m4 k-p4 s5 d-m1 d-m1
1
0 5
2
0 104 0 1
0 109 -1 0
1
end_operator
begin_operator
move k-m3 k-p5 k-m4 k-p5 s4 d-m1 d-p0
1
0 4
2
0 104 0 1
0 89 -1 0
1
end_operator
begin_operator
move k-m3 k-p5 k-m4 k-p6 s3 d-m1 d-p1
1
0 3
2
0 104 0 1
0 48 -1 0
1
end_operator
begin_operator
move k-m3 k-p6 k-m2 k-p5 s7 d-p1 d-m1
1
0 7
2
0 159 -1 0
0 68 0 1
1
end_operator
begin_operator
move k-m3 k-p6 k-m2 k-p6 s0 d-p1 d-p0
1
0 0
2
0 88 -1 0
0 68 0 1
1
end_operator
begin_operator
move k-m3 k-p6 k-m2 k-p7 s1 d-p1 d-p1
1
0 1
2
0 47 -1 0
0 68 0 1
1
end_operator
begin_operator
move k-m3 k-p6 k-m3 k-p5 s6 d-p0 d-m1
1
0 6
2
0 104 -1 0
0 68 0 1
1
end_operator
begin_operator
move k-m3 k-p6 k-m3 k-p7 s2 d-p0 d-p1
1
0 2
2
0 68 0 1
0 32 -1 0
1
end_operator
begin_operator
move k-m3 k-p6 k-m4 k-p5 s5 d-m1 d-m1
1
0 5
2
0 68 0 1
0 89 -1 0
1
end_operator
begin_operator
move k-m3 k-p6 k-m4 k-p6 s4 d-m1 d-p0
1
0 4
2
0 68 0 1
0 48 -1 0
1
end_operator
begin_operator
move k-m3 k-p6 k-m4 k-p7 s3 d-m1 d-p1
1
0 3
2
0 68 0 1
0 12 -1 0
1
end_operator
begin_operator
move k-m3 k-p7 k-m2 k-p6 s7 d-p1 d-m1
1
0 7
2
0 88 -1 0
0 32 0 1
1
end_operator
begin_operator
move k-m3 k-p7 k-m2 k-p7 s0 d-p1 d-p0
1
0 0
2
0 47 -1 0
0 32 0 1
1
end_operator
begin_operator
move k-m3 k-p7 k-m3 k-p6 s6 d-p0 d-m1
1
0 6
2
0 68 -1 0
0 32 0 1
1
end_operator
begin_operator
move k-m3 k-p7 k-m4 k-p6 s5 d-m1 d-m1
1
0 5
2
0 32 0 1
0 48 -1 0
1
end_operator
begin_operator
move k-m3 k-p7 k-m4 k-p7 s4 d-m1 d-p0
1
0 4
2
0 32 0 1
0 12 -1 0
1
end_operator
begin_operator
move k-m4 k-m1 k-m3 k-p0 s1 d-p1 d-p1
1
0 1
2
0 5 -1 0
0 136 0 1
1
end_operator
begin_operator
move k-m4 k-m1 k-m4 k-m2 s6 d-p0 d-m1
1
0 6
2
0 136 0 1
0 132 -1 0
1
end_operator
begin_operator
move k-m4 k-m1 k-m4 k-p0 s2 d-p0 d-p1
1
0 2
2
0 136 0 1
0 145 -1 0
1
end_operator
begin_operator
move k-m4 k-m1 k-m5 k-m1 s4 d-m1 d-p0
1
0 4
2
0 136 0 1
0 137 -1 0
1
end_operator
begin_operator
move k-m4 k-m1 k-m5 k-m2 s5 d-m1 d-m1
1
0 5
2
0 136 0 1
0 133 -1 0
1
end_operator
begin_operator
move k-m4 k-m1 k-m5 k-p0 s3 d-m1 d-p1
1
0 3
2
0 136 0 1
0 146 -1 0
1
end_operator
begin_operator
move k-m4 k-m2 k-m3 k-m3 s7 d-p1 d-m1
1
0 7
2
0 128 -1 0
0 132 0 1
1
end_operator
begin_operator
move k-m4 k-m2 k-m4 k-m1 s2 d-p0 d-p1
1
0 2
2
0 136 -1 0
0 132 0 1
1
end_operator
begin_operator
move k-m4 k-m2 k-m4 k-m3 s6 d-p0 d-m1
1
0 6
2
0 132 0 1
0 129 -1 0
1
end_operator
begin_operator
move k-m4 k-m2 k-m5 k-m1 s3 d-m1 d-p1
1
0 3
2
0 132 0 1
0 137 -1 0
1
end_operator
begin_operator
move k-m4 k-m2 k-m5 k-m2 s4 d-m1 d-p0
1
0 4
2
0 132 0 1
0 133 -1 0
1
end_operator
begin_operator
move k-m4 k-m2 k-m5 k-m3 s5 d-m1 d-m1
1
0 5
2
0 132 0 1
0 105 -1 0
1
end_operator
begin_operator
move k-m4 k-m3 k-m3 k-m3 s0 d-p1 d-p0
1
0 0
2
0 128 -1 0
0 129 0 1
1
end_operator
begin_operator
move k-m4 k-m3 k-m3 k-m4 s7 d-p1 d-m1
1
0 7
2
0 126 -1 0
0 129 0 1
1
end_operator
begin_operator
move k-m4 k-m3 k-m4 k-m2 s2 d-p0 d-p1
1
0 2
2
0 132 -1 0
0 129 0 1
1
end_operator
begin_operator
move k-m4 k-m3 k-m4 k-m4 s6 d-p0 d-m1
1
0 6
2
0 129 0 1
0 106 -1 0
1
end_operator
begin_operator
move k-m4 k-m3 k-m5 k-m2 s3 d-m1 d-p1
1
0 3
2
0 129 0 1
0 133 -1 0
1
end_operator
begin_operator
move k-m4 k-m3 k-m5 k-m3 s4 d-m1 d-p0
1
0 4
2
0 129 0 1
0 105 -1 0
1
end_operator
begin_operator
move k-m4 k-m3 k-m5 k-m4 s5 d-m1 d-m1
1
0 5
2
0 129 0 1
0 87 -1 0
1
end_operator
begin_operator
move k-m4 k-m4 k-m3 k-m3 s1 d-p1 d-p1
1
0 1
2
0 128 -1 0
0 106 0 1
1
end_operator
begin_operator
move k-m4 k-m4 k-m3 k-m4 s0 d-p1 d-p0
1
0 0
2
0 126 -1 0
0 106 0 1
1
end_operator
begin_operator
move k-m4 k-m4 k-m3 k-m5 s7 d-p1 d-m1
1
0 7
2
0 102 -1 0
0 106 0 1
1
end_operator
begin_operator
move k-m4 k-m4 k-m4 k-m3 s2 d-p0 d-p1
1
0 2
2
0 129 -1 0
0 106 0 1
1
end_operator
begin_operator
move k-m4 k-m4 k-m4 k-m5 s6 d-p0 d-m1
1
0 6
2
0 106 0 1
0 86 -1 0
1
end_operator
begin_operator
move k-m4 k-m4 k-m5 k-m3 s3 d-m1 d-p1
1
0 3
2
0 106 0 1
0 105 -1 0
1
end_operator
begin_operator
move k-m4 k-m4 k-m5 k-m4 s4 d-m1 d-p0
1
0 4
2
0 106 0 1
0 87 -1 0
1
end_operator
begin_operator
move k-m4 k-m4 k-m5 k-m5 s5 d-m1 d-m1
1
0 5
2
0 106 0 1
0 50 -1 0
1
end_operator
begin_operator
move k-m4 k-m5 k-m3 k-m4 s1 d-p1 d-p1
1
0 1
2
0 126 -1 0
0 86 0 1
1
end_operator
begin_operator
move k-m4 k-m5 k-m3 k-m5 s0 d-p1 d-p0
1
0 0
2
0 102 -1 0
0 86 0 1
1
end_operator
begin_operator
move k-m4 k-m5 k-m3 k-m6 s7 d-p1 d-m1
1
0 7
2
0 66 -1 0
0 86 0 1
1
end_operator
begin_operator
move k-m4 k-m5 k-m4 k-m4 s2 d-p0 d-p1
1
0 2
2
0 106 -1 0
0 86 0 1
1
end_operator
begin_operator
move k-m4 k-m5 k-m4 k-m6 s6 d-p0 d-m1
1
0 6
2
0 86 0 1
0 46 -1 0
1
end_operator
begin_operator
move k-m4 k-m5 k-m5 k-m4 s3 d-m1 d-p1
1
0 3
2
0 86 0 1
0 87 -1 0
1
end_operator
begin_operator
move k-m4 k-m5 k-m5 k-m5 s4 d-m1 d-p0
1
0 4
2
0 86 0 1
0 50 -1 0
1
end_operator
begin_operator
move k-m4 k-m5 k-m5 k-m6 s5 d-m1 d-m1
1
0 5
2
0 86 0 1
0 30 -1 0
1
end_operator
begin_operator
move k-m4 k-m6 k-m3 k-m5 s1 d-p1 d-p1
1
0 1
2
0 102 -1 0
0 46 0 1
1
end_operator
begin_operator
move k-m4 k-m6 k-m3 k-m6 s0 d-p1 d-p0
1
0 0
2
0 66 -1 0
0 46 0 1
1
end_operator
begin_operator
move k-m4 k-m6 k-m3 k-m7 s7 d-p1 d-m1
1
0 7
2
0 29 -1 0
0 46 0 1
1
end_operator
begin_operator
move k-m4 k-m6 k-m4 k-m5 s2 d-p0 d-p1
1
0 2
2
0 86 -1 0
0 46 0 1
1
end_operator
begin_operator
move k-m4 k-m6 k-m4 k-m7 s6 d-p0 d-m1
1
0 6
2
0 46 0 1
0 11 -1 0
1
end_operator
begin_operator
move k-m4 k-m6 k-m5 k-m5 s3 d-m1 d-p1
1
0 3
2
0 46 0 1
0 50 -1 0
1
end_operator
begin_operator
move k-m4 k-m6 k-m5 k-m6 s4 d-m1 d-p0
1
0 4
2
0 46 0 1
0 30 -1 0
1
end_operator
begin_operator
move k-m4 k-m7 k-m3 k-m6 s1 d-p1 d-p1
1
0 1
2
0 66 -1 0
0 11 0 1
1
end_operator
begin_operator
move k-m4 k-m7 k-m3 k-m7 s0 d-p1 d-p0
1
0 0
2
0 29 -1 0
0 11 0 1
1
end_operator
begin_operator
move k-m4 k-m7 k-m4 k-m6 s2 d-p0 d-p1
1
0 2
2
0 46 -1 0
0 11 0 1
1
end_operator
begin_operator
move k-m4 k-m7 k-m5 k-m6 s3 d-m1 d-p1
1
0 3
2
0 11 0 1
0 30 -1 0
1
end_operator
begin_operator
move k-m4 k-p0 k-m3 k-p0 s0 d-p1 d-p0
1
0 0
2
0 5 -1 0
0 145 0 1
1
end_operator
begin_operator
move k-m4 k-p0 k-m4 k-m1 s6 d-p0 d-m1
1
0 6
2
0 136 -1 0
0 145 0 1
1
end_operator
begin_operator
move k-m4 k-p0 k-m4 k-p1 s2 d-p0 d-p1
1
0 2
2
0 145 0 1
0 149 -1 0
1
end_operator
begin_operator
move k-m4 k-p0 k-m5 k-m1 s5 d-m1 d-m1
1
0 5
2
0 145 0 1
0 137 -1 0
1
end_operator
begin_operator
move k-m4 k-p0 k-m5 k-p0 s4 d-m1 d-p0
1
0 4
2
0 145 0 1
0 146 -1 0
1
end_operator
begin_operator
move k-m4 k-p0 k-m5 k-p1 s3 d-m1 d-p1
1
0 3
2
0 145 0 1
0 150 -1 0
1
end_operator
begin_operator
move k-m4 k-p1 k-m3 k-p0 s7 d-p1 d-m1
1
0 7
2
0 5 -1 0
0 149 0 1
1
end_operator
begin_operator
move k-m4 k-p1 k-m4 k-p0 s6 d-p0 d-m1
1
0 6
2
0 145 -1 0
0 149 0 1
1
end_operator
begin_operator
move k-m4 k-p1 k-m4 k-p2 s2 d-p0 d-p1
1
0 2
2
0 149 0 1
0 152 -1 0
1
end_operator
begin_operator
move k-m4 k-p1 k-m5 k-p0 s5 d-m1 d-m1
1
0 5
2
0 149 0 1
0 146 -1 0
1
end_operator
begin_operator
move k-m4 k-p1 k-m5 k-p1 s4 d-m1 d-p0
1
0 4
2
0 149 0 1
0 150 -1 0
1
end_operator
begin_operator
move k-m4 k-p1 k-m5 k-p2 s3 d-m1 d-p1
1
0 3
2
0 149 0 1
0 151 -1 0
1
end_operator
begin_operator
move k-m4 k-p2 k-m3 k-p3 s1 d-p1 d-p1
1
0 1
2
0 154 -1 0
0 152 0 1
1
end_operator
begin_operator
move k-m4 k-p2 k-m4 k-p1 s6 d-p0 d-m1
1
0 6
2
0 149 -1 0
0 152 0 1
1
end_operator
begin_operator
move k-m4 k-p2 k-m4 k-p3 s2 d-p0 d-p1
1
0 2
2
0 152 0 1
0 153 -1 0
1
end_operator
begin_operator
move k-m4 k-p2 k-m5 k-p1 s5 d-m1 d-m1
1
0 5
2
0 152 0 1
0 150 -1 0
1
end_operator
begin_operator
move k-m4 k-p2 k-m5 k-p2 s4 d-m1 d-p0
1
0 4
2
0 152 0 1
0 151 -1 0
1
end_operator
begin_operator
move k-m4 k-p2 k-m5 k-p3 s3 d-m1 d-p1
1
0 3
2
0 152 0 1
0 108 -1 0
1
end_operator
begin_operator
move k-m4 k-p3 k-m3 k-p3 s0 d-p1 d-p0
1
0 0
2
0 154 -1 0
0 153 0 1
1
end_operator
begin_operator
move k-m4 k-p3 k-m3 k-p4 s1 d-p1 d-p1
1
0 1
2
0 155 -1 0
0 153 0 1
1
end_operator
begin_operator
move k-m4 k-p3 k-m4 k-p2 s6 d-p0 d-m1
1
0 6
2
0 152 -1 0
0 153 0 1
1
end_operator
begin_operator
move k-m4 k-p3 k-m4 k-p4 s2 d-p0 d-p1
1
0 2
2
0 153 0 1
0 109 -1 0
1
end_operator
begin_operator
move k-m4 k-p3 k-m5 k-p2 s5 d-m1 d-m1
1
0 5
2
0 153 0 1
0 151 -1 0
1
end_operator
begin_operator
move k-m4 k-p3 k-m5 k-p3 s4 d-m1 d-p0
1
0 4
2
0 153 0 1
0 108 -1 0
1
end_operator
begin_operator
move k-m4 k-p3 k-m5 k-p4 s3 d-m1 d-p1
1
0 3
2
0 153 0 1
0 90 -1 0
1
end_operator
begin_operator
move k-m4 k-p4 k-m3 k-p3 s7 d-p1 d-m1
1
0 7
2
0 154 -1 0
0 109 0 1
1
end_operator
begin_operator
move k-m4 k-p4 k-m3 k-p4 s0 d-p1 d-p0
1
0 0
2
0 155 -1 0
0 109 0 1
1
end_operator
begin_operator
move k-m4 k-p4 k-m3 k-p5 s1 d-p1 d-p1
1
0 1
2
0 104 -1 0
0 109 0 1
1
end_operator
begin_operator
move k-m4 k-p4 k-m4 k-p3 s6 d-p0 d-m1
1
0 6
2
0 153 -1 0
0 109 0 1
1
end_operator
begin_operator
move k-m4 k-p4 k-m4 k-p5 s2 d-p0 d-p1
1
0 2
2
0 109 0 1
0 89 -1 0
1
end_operator
begin_operator
move k-m4 k-p4 k-m5 k-p3 s5 d-m1 d-m1
1
0 5
2
0 109 0 1
0 108 -1 0
1
end_operator
begin_operator
move k-m4 k-p4 k-m5 k-p4 s4 d-m1 d-p0
1
0 4
2
0 109 0 1
0 90 -1 0
1
end_operator
begin_operator
move k-m4 k-p4 k-m5 k-p5 s3 d-m1 d-p1
1
0 3
2
0 109 0 1
0 53 -1 0
1
end_operator
begin_operator
move k-m4 k-p5 k-m3 k-p4 s7 d-p1 d-m1
1
0 7
2
0 155 -1 0
0 89 0 1
1
end_operator
begin_operator
move k-m4 k-p5 k-m3 k-p5 s0 d-p1 d-p0
1
0 0
2
0 104 -1 0
0 89 0 1
1
end_operator
begin_operator
move k-m4 k-p5 k-m3 k-p6 s1 d-p1 d-p1
1
0 1
2
0 68 -1 0
0 89 0 1
1
end_operator
begin_operator
move k-m4 k-p5 k-m4 k-p4 s6 d-p0 d-m1
1
0 6
2
0 109 -1 0
0 89 0 1
1
end_operator
begin_operator
move k-m4 k-p5 k-m4 k-p6 s2 d-p0 d-p1
1
0 2
2
0 89 0 1
0 48 -1 0
1
end_operator
begin_operator
move k-m4 k-p5 k-m5 k-p4 s5 d-m1 d-m1
1
0 5
2
0 89 0 1
0 90 -1 0
1
end_operator
begin_operator
move k-m4 k-p5 k-m5 k-p5 s4 d-m1 d-p0
1
0 4
2
0 89 0 1
0 53 -1 0
1
end_operator
begin_operator
move k-m4 k-p5 k-m5 k-p6 s3 d-m1 d-p1
1
0 3
2
0 89 0 1
0 33 -1 0
1
end_operator
begin_operator
move k-m4 k-p6 k-m3 k-p5 s7 d-p1 d-m1
1
0 7
2
0 104 -1 0
0 48 0 1
1
end_operator
begin_operator
move k-m4 k-p6 k-m3 k-p6 s0 d-p1 d-p0
1
0 0
2
0 68 -1 0
0 48 0 1
1
end_operator
begin_operator
move k-m4 k-p6 k-m3 k-p7 s1 d-p1 d-p1
1
0 1
2
0 32 -1 0
0 48 0 1
1
end_operator
begin_operator
move k-m4 k-p6 k-m4 k-p5 s6 d-p0 d-m1
1
0 6
2
0 89 -1 0
0 48 0 1
1
end_operator
begin_operator
move k-m4 k-p6 k-m4 k-p7 s2 d-p0 d-p1
1
0 2
2
0 48 0 1
0 12 -1 0
1
end_operator
begin_operator
move k-m4 k-p6 k-m5 k-p5 s5 d-m1 d-m1
1
0 5
2
0 48 0 1
0 53 -1 0
1
end_operator
begin_operator
move k-m4 k-p6 k-m5 k-p6 s4 d-m1 d-p0
1
0 4
2
0 48 0 1
0 33 -1 0
1
end_operator
begin_operator
move k-m4 k-p7 k-m3 k-p6 s7 d-p1 d-m1
1
0 7
2
0 68 -1 0
0 12 0 1
1
end_operator
begin_operator
move k-m4 k-p7 k-m3 k-p7 s0 d-p1 d-p0
1
0 0
2
0 32 -1 0
0 12 0 1
1
end_operator
begin_operator
move k-m4 k-p7 k-m4 k-p6 s6 d-p0 d-m1
1
0 6
2
0 48 -1 0
0 12 0 1
1
end_operator
begin_operator
move k-m4 k-p7 k-m5 k-p6 s5 d-m1 d-m1
1
0 5
2
0 12 0 1
0 33 -1 0
1
end_operator
begin_operator
move k-m5 k-m1 k-m4 k-m1 s0 d-p1 d-p0
1
0 0
2
0 136 -1 0
0 137 0 1
1
end_operator
begin_operator
move k-m5 k-m1 k-m4 k-m2 s7 d-p1 d-m1
1
0 7
2
0 132 -1 0
0 137 0 1
1
end_operator
begin_operator
move k-m5 k-m1 k-m4 k-p0 s1 d-p1 d-p1
1
0 1
2
0 145 -1 0
0 137 0 1
1
end_operator
begin_operator
move k-m5 k-m1 k-m5 k-m2 s6 d-p0 d-m1
1
0 6
2
0 137 0 1
0 133 -1 0
1
end_operator
begin_operator
move k-m5 k-m1 k-m5 k-p0 s2 d-p0 d-p1
1
0 2
2
0 137 0 1
0 146 -1 0
1
end_operator
begin_operator
move k-m5 k-m1 k-m6 k-m1 s4 d-m1 d-p0
1
0 4
2
0 137 0 1
0 107 -1 0
1
end_operator
begin_operator
move k-m5 k-m1 k-m6 k-m2 s5 d-m1 d-m1
1
0 5
2
0 137 0 1
0 91 -1 0
1
end_operator
begin_operator
move k-m5 k-m1 k-m6 k-p0 s3 d-m1 d-p1
1
0 3
2
0 137 0 1
0 111 -1 0
1
end_operator
begin_operator
move k-m5 k-m2 k-m4 k-m1 s1 d-p1 d-p1
1
0 1
2
0 136 -1 0
0 133 0 1
1
end_operator
begin_operator
move k-m5 k-m2 k-m4 k-m2 s0 d-p1 d-p0
1
0 0
2
0 132 -1 0
0 133 0 1
1
end_operator
begin_operator
move k-m5 k-m2 k-m4 k-m3 s7 d-p1 d-m1
1
0 7
2
0 129 -1 0
0 133 0 1
1
end_operator
begin_operator
move k-m5 k-m2 k-m5 k-m1 s2 d-p0 d-p1
1
0 2
2
0 137 -1 0
0 133 0 1
1
end_operator
begin_operator
move k-m5 k-m2 k-m5 k-m3 s6 d-p0 d-m1
1
0 6
2
0 133 0 1
0 105 -1 0
1
end_operator
begin_operator
move k-m5 k-m2 k-m6 k-m1 s3 d-m1 d-p1
1
0 3
2
0 133 0 1
0 107 -1 0
1
end_operator
begin_operator
move k-m5 k-m2 k-m6 k-m2 s4 d-m1 d-p0
1
0 4
2
0 133 0 1
0 91 -1 0
1
end_operator
begin_operator
move k-m5 k-m2 k-m6 k-m3 s5 d-m1 d-m1
1
0 5
2
0 133 0 1
0 69 -1 0
1
end_operator
begin_operator
move k-m5 k-m3 k-m4 k-m2 s1 d-p1 d-p1
1
0 1
2
0 132 -1 0
0 105 0 1
1
end_operator
begin_operator
move k-m5 k-m3 k-m4 k-m3 s0 d-p1 d-p0
1
0 0
2
0 129 -1 0
0 105 0 1
1
end_operator
begin_operator
move k-m5 k-m3 k-m4 k-m4 s7 d-p1 d-m1
1
0 7
2
0 106 -1 0
0 105 0 1
1
end_operator
begin_operator
move k-m5 k-m3 k-m5 k-m2 s2 d-p0 d-p1
1
0 2
2
0 133 -1 0
0 105 0 1
1
end_operator
begin_operator
move k-m5 k-m3 k-m5 k-m4 s6 d-p0 d-m1
1
0 6
2
0 105 0 1
0 87 -1 0
1
end_operator
begin_operator
move k-m5 k-m3 k-m6 k-m2 s3 d-m1 d-p1
1
0 3
2
0 105 0 1
0 91 -1 0
1
end_operator
begin_operator
move k-m5 k-m3 k-m6 k-m3 s4 d-m1 d-p0
1
0 4
2
0 105 0 1
0 69 -1 0
1
end_operator
begin_operator
move k-m5 k-m3 k-m6 k-m4 s5 d-m1 d-m1
1
0 5
2
0 105 0 1
0 49 -1 0
1
end_operator
begin_operator
move k-m5 k-m4 k-m4 k-m3 s1 d-p1 d-p1
1
0 1
2
0 129 -1 0
0 87 0 1
1
end_operator
begin_operator
move k-m5 k-m4 k-m4 k-m4 s0 d-p1 d-p0
1
0 0
2
0 106 -1 0
0 87 0 1
1
end_operator
begin_operator
move k-m5 k-m4 k-m4 k-m5 s7 d-p1 d-m1
1
0 7
2
0 86 -1 0
0 87 0 1
1
end_operator
begin_operator
move k-m5 k-m4 k-m5 k-m3 s2 d-p0 d-p1
1
0 2
2
0 105 -1 0
0 87 0 1
1
end_operator
begin_operator
move k-m5 k-m4 k-m5 k-m5 s6 d-p0 d-m1
1
0 6
2
0 87 0 1
0 50 -1 0
1
end_operator
begin_operator
move k-m5 k-m4 k-m6 k-m3 s3 d-m1 d-p1
1
0 3
2
0 87 0 1
0 69 -1 0
1
end_operator
begin_operator
move k-m5 k-m4 k-m6 k-m4 s4 d-m1 d-p0
1
0 4
2
0 87 0 1
0 49 -1 0
1
end_operator
begin_operator
move k-m5 k-m4 k-m6 k-m5 s5 d-m1 d-m1
1
0 5
2
0 87 0 1
0 31 -1 0
1
end_operator
begin_operator
move k-m5 k-m5 k-m4 k-m4 s1 d-p1 d-p1
1
0 1
2
0 106 -1 0
0 50 0 1
1
end_operator
begin_operator
move k-m5 k-m5 k-m4 k-m5 s0 d-p1 d-p0
1
0 0
2
0 86 -1 0
0 50 0 1
1
end_operator
begin_operator
move k-m5 k-m5 k-m4 k-m6 s7 d-p1 d-m1
1
0 7
2
0 46 -1 0
0 50 0 1
1
end_operator
begin_operator
move k-m5 k-m5 k-m5 k-m4 s2 d-p0 d-p1
1
0 2
2
0 87 -1 0
0 50 0 1
1
end_operator
begin_operator
move k-m5 k-m5 k-m5 k-m6 s6 d-p0 d-m1
1
0 6
2
0 50 0 1
0 30 -1 0
1
end_operator
begin_operator
move k-m5 k-m5 k-m6 k-m4 s3 d-m1 d-p1
1
0 3
2
0 50 0 1
0 49 -1 0
1
end_operator
begin_operator
move k-m5 k-m5 k-m6 k-m5 s4 d-m1 d-p0
1
0 4
2
0 50 0 1
0 31 -1 0
1
end_operator
begin_operator
move k-m5 k-m6 k-m4 k-m5 s1 d-p1 d-p1
1
0 1
2
0 86 -1 0
0 30 0 1
1
end_operator
begin_operator
move k-m5 k-m6 k-m4 k-m6 s0 d-p1 d-p0
1
0 0
2
0 46 -1 0
0 30 0 1
1
end_operator
begin_operator
move k-m5 k-m6 k-m4 k-m7 s7 d-p1 d-m1
1
0 7
2
0 11 -1 0
0 30 0 1
1
end_operator
begin_operator
move k-m5 k-m6 k-m5 k-m5 s2 d-p0 d-p1
1
0 2
2
0 50 -1 0
0 30 0 1
1
end_operator
begin_operator
move k-m5 k-m6 k-m6 k-m5 s3 d-m1 d-p1
1
0 3
2
0 30 0 1
0 31 -1 0
1
end_operator
begin_operator
move k-m5 k-p0 k-m4 k-m1 s7 d-p1 d-m1
1
0 7
2
0 136 -1 0
0 146 0 1
1
end_operator
begin_operator
move k-m5 k-p0 k-m4 k-p0 s0 d-p1 d-p0
1
0 0
2
0 145 -1 0
0 146 0 1
1
end_operator
begin_operator
move k-m5 k-p0 k-m4 k-p1 s1 d-p1 d-p1
1
0 1
2
0 149 -1 0
0 146 0 1
1
end_operator
begin_operator
move k-m5 k-p0 k-m5 k-m1 s6 d-p0 d-m1
1
0 6
2
0 137 -1 0
0 146 0 1
1
end_operator
begin_operator
move k-m5 k-p0 k-m5 k-p1 s2 d-p0 d-p1
1
0 2
2
0 146 0 1
0 150 -1 0
1
end_operator
begin_operator
move k-m5 k-p0 k-m6 k-m1 s5 d-m1 d-m1
1
0 5
2
0 146 0 1
0 107 -1 0
1
end_operator
begin_operator
move k-m5 k-p0 k-m6 k-p0 s4 d-m1 d-p0
1
0 4
2
0 146 0 1
0 111 -1 0
1
end_operator
begin_operator
move k-m5 k-p0 k-m6 k-p1 s3 d-m1 d-p1
1
0 3
2
0 146 0 1
0 110 -1 0
1
end_operator
begin_operator
move k-m5 k-p1 k-m4 k-p0 s7 d-p1 d-m1
1
0 7
2
0 145 -1 0
0 150 0 1
1
end_operator
begin_operator
move k-m5 k-p1 k-m4 k-p1 s0 d-p1 d-p0
1
0 0
2
0 149 -1 0
0 150 0 1
1
end_operator
begin_operator
move k-m5 k-p1 k-m4 k-p2 s1 d-p1 d-p1
1
0 1
2
0 152 -1 0
0 150 0 1
1
end_operator
begin_operator
move k-m5 k-p1 k-m5 k-p0 s6 d-p0 d-m1
1
0 6
2
0 146 -1 0
0 150 0 1
1
end_operator
begin_operator
move k-m5 k-p1 k-m5 k-p2 s2 d-p0 d-p1
1
0 2
2
0 150 0 1
0 151 -1 0
1
end_operator
begin_operator
move k-m5 k-p1 k-m6 k-p0 s5 d-m1 d-m1
1
0 5
2
0 150 0 1
0 111 -1 0
1
end_operator
begin_operator
move k-m5 k-p1 k-m6 k-p1 s4 d-m1 d-p0
1
0 4
2
0 150 0 1
0 110 -1 0
1
end_operator
begin_operator
move k-m5 k-p1 k-m6 k-p2 s3 d-m1 d-p1
1
0 3
2
0 150 0 1
0 92 -1 0
1
end_operator
begin_operator
move k-m5 k-p2 k-m4 k-p1 s7 d-p1 d-m1
1
0 7
2
0 149 -1 0
0 151 0 1
1
end_operator
begin_operator
move k-m5 k-p2 k-m4 k-p2 s0 d-p1 d-p0
1
0 0
2
0 152 -1 0
0 151 0 1
1
end_operator
begin_operator
move k-m5 k-p2 k-m4 k-p3 s1 d-p1 d-p1
1
0 1
2
0 153 -1 0
0 151 0 1
1
end_operator
begin_operator
move k-m5 k-p2 k-m5 k-p1 s6 d-p0 d-m1
1
0 6
2
0 150 -1 0
0 151 0 1
1
end_operator
begin_operator
move k-m5 k-p2 k-m5 k-p3 s2 d-p0 d-p1
1
0 2
2
0 151 0 1
0 108 -1 0
1
end_operator
begin_operator
move k-m5 k-p2 k-m6 k-p1 s5 d-m1 d-m1
1
0 5
2
0 151 0 1
0 110 -1 0
1
end_operator
begin_operator
move k-m5 k-p2 k-m6 k-p2 s4 d-m1 d-p0
1
0 4
2
0 151 0 1
0 92 -1 0
1
end_operator
begin_operator
move k-m5 k-p2 k-m6 k-p3 s3 d-m1 d-p1
1
0 3
2
0 151 0 1
0 71 -1 0
1
end_operator
begin_operator
move k-m5 k-p3 k-m4 k-p2 s7 d-p1 d-m1
1
0 7
2
0 152 -1 0
0 108 0 1
1
end_operator
begin_operator
move k-m5 k-p3 k-m4 k-p3 s0 d-p1 d-p0
1
0 0
2
0 153 -1 0
0 108 0 1
1
end_operator
begin_operator
move k-m5 k-p3 k-m4 k-p4 s1 d-p1 d-p1
1
0 1
2
0 109 -1 0
0 108 0 1
1
end_operator
begin_operator
move k-m5 k-p3 k-m5 k-p2 s6 d-p0 d-m1
1
0 6
2
0 151 -1 0
0 108 0 1
1
end_operator
begin_operator
move k-m5 k-p3 k-m5 k-p4 s2 d-p0 d-p1
1
0 2
2
0 108 0 1
0 90 -1 0
1
end_operator
begin_operator
move k-m5 k-p3 k-m6 k-p2 s5 d-m1 d-m1
1
0 5
2
0 108 0 1
0 92 -1 0
1
end_operator
begin_operator
move k-m5 k-p3 k-m6 k-p3 s4 d-m1 d-p0
1
0 4
2
0 108 0 1
0 71 -1 0
1
end_operator
begin_operator
move k-m5 k-p3 k-m6 k-p4 s3 d-m1 d-p1
1
0 3
2
0 108 0 1
0 52 -1 0
1
end_operator
begin_operator
move k-m5 k-p4 k-m4 k-p3 s7 d-p1 d-m1
1
0 7
2
0 153 -1 0
0 90 0 1
1
end_operator
begin_operator
move k-m5 k-p4 k-m4 k-p4 s0 d-p1 d-p0
1
0 0
2
0 109 -1 0
0 90 0 1
1
end_operator
begin_operator
move k-m5 k-p4 k-m4 k-p5 s1 d-p1 d-p1
1
0 1
2
0 89 -1 0
0 90 0 1
1
end_operator
begin_operator
move k-m5 k-p4 k-m5 k-p3 s6 d-p0 d-m1
1
0 6
2
0 108 -1 0
0 90 0 1
1
end_operator
begin_operator
move k-m5 k-p4 k-m5 k-p5 s2 d-p0 d-p1
1
0 2
2
0 90 0 1
0 53 -1 0
1
end_operator
begin_operator
move k-m5 k-p4 k-m6 k-p3 s5 d-m1 d-m1
1
0 5
2
0 90 0 1
0 71 -1 0
1
end_operator
begin_operator
move k-m5 k-p4 k-m6 k-p4 s4 d-m1 d-p0
1
0 4
2
0 90 0 1
0 52 -1 0
1
end_operator
begin_operator
move k-m5 k-p4 k-m6 k-p5 s3 d-m1 d-p1
1
0 3
2
0 90 0 1
0 34 -1 0
1
end_operator
begin_operator
move k-m5 k-p5 k-m4 k-p4 s7 d-p1 d-m1
1
0 7
2
0 109 -1 0
0 53 0 1
1
end_operator
begin_operator
move k-m5 k-p5 k-m4 k-p5 s0 d-p1 d-p0
1
0 0
2
0 89 -1 0
0 53 0 1
1
end_operator
begin_operator
move k-m5 k-p5 k-m4 k-p6 s1 d-p1 d-p1
1
0 1
2
0 48 -1 0
0 53 0 1
1
end_operator
begin_operator
move k-m5 k-p5 k-m5 k-p4 s6 d-p0 d-m1
1
0 6
2
0 90 -1 0
0 53 0 1
1
end_operator
begin_operator
move k-m5 k-p5 k-m5 k-p6 s2 d-p0 d-p1
1
0 2
2
0 53 0 1
0 33 -1 0
1
end_operator
begin_operator
move k-m5 k-p5 k-m6 k-p4 s5 d-m1 d-m1
1
0 5
2
0 53 0 1
0 52 -1 0
1
end_operator
begin_operator
move k-m5 k-p5 k-m6 k-p5 s4 d-m1 d-p0
1
0 4
2
0 53 0 1
0 34 -1 0
1
end_operator
begin_operator
move k-m5 k-p6 k-m4 k-p5 s7 d-p1 d-m1
1
0 7
2
0 89 -1 0
0 33 0 1
1
end_operator
begin_operator
move k-m5 k-p6 k-m4 k-p6 s0 d-p1 d-p0
1
0 0
2
0 48 -1 0
0 33 0 1
1
end_operator
begin_operator
move k-m5 k-p6 k-m4 k-p7 s1 d-p1 d-p1
1
0 1
2
0 12 -1 0
0 33 0 1
1
end_operator
begin_operator
move k-m5 k-p6 k-m5 k-p5 s6 d-p0 d-m1
1
0 6
2
0 53 -1 0
0 33 0 1
1
end_operator
begin_operator
move k-m5 k-p6 k-m6 k-p5 s5 d-m1 d-m1
1
0 5
2
0 33 0 1
0 34 -1 0
1
end_operator
begin_operator
move k-m6 k-m1 k-m5 k-m1 s0 d-p1 d-p0
1
0 0
2
0 137 -1 0
0 107 0 1
1
end_operator
begin_operator
move k-m6 k-m1 k-m5 k-m2 s7 d-p1 d-m1
1
0 7
2
0 133 -1 0
0 107 0 1
1
end_operator
begin_operator
move k-m6 k-m1 k-m5 k-p0 s1 d-p1 d-p1
1
0 1
2
0 146 -1 0
0 107 0 1
1
end_operator
begin_operator
move k-m6 k-m1 k-m6 k-m2 s6 d-p0 d-m1
1
0 6
2
0 107 0 1
0 91 -1 0
1
end_operator
begin_operator
move k-m6 k-m1 k-m6 k-p0 s2 d-p0 d-p1
1
0 2
2
0 107 0 1
0 111 -1 0
1
end_operator
begin_operator
move k-m6 k-m1 k-m7 k-m1 s4 d-m1 d-p0
1
0 4
2
0 107 0 1
0 70 -1 0
1
end_operator
begin_operator
move k-m6 k-m1 k-m7 k-m2 s5 d-m1 d-m1
1
0 5
2
0 107 0 1
0 51 -1 0
1
end_operator
begin_operator
move k-m6 k-m1 k-m7 k-p0 s3 d-m1 d-p1
1
0 3
2
0 107 0 1
0 73 -1 0
1
end_operator
begin_operator
move k-m6 k-m2 k-m5 k-m1 s1 d-p1 d-p1
1
0 1
2
0 137 -1 0
0 91 0 1
1
end_operator
begin_operator
move k-m6 k-m2 k-m5 k-m2 s0 d-p1 d-p0
1
0 0
2
0 133 -1 0
0 91 0 1
1
end_operator
begin_operator
move k-m6 k-m2 k-m5 k-m3 s7 d-p1 d-m1
1
0 7
2
0 105 -1 0
0 91 0 1
1
end_operator
begin_operator
move k-m6 k-m2 k-m6 k-m1 s2 d-p0 d-p1
1
0 2
2
0 107 -1 0
0 91 0 1
1
end_operator
begin_operator
move k-m6 k-m2 k-m6 k-m3 s6 d-p0 d-m1
1
0 6
2
0 91 0 1
0 69 -1 0
1
end_operator
begin_operator
move k-m6 k-m2 k-m7 k-m1 s3 d-m1 d-p1
1
0 3
2
0 91 0 1
0 70 -1 0
1
end_operator
begin_operator
move k-m6 k-m2 k-m7 k-m2 s4 d-m1 d-p0
1
0 4
2
0 91 0 1
0 51 -1 0
1
end_operator
begin_operator
move k-m6 k-m2 k-m7 k-m3 s5 d-m1 d-m1
1
0 5
2
0 91 0 1
0 35 -1 0
1
end_operator
begin_operator
move k-m6 k-m3 k-m5 k-m2 s1 d-p1 d-p1
1
0 1
2
0 133 -1 0
0 69 0 1
1
end_operator
begin_operator
move k-m6 k-m3 k-m5 k-m3 s0 d-p1 d-p0
1
0 0
2
0 105 -1 0
0 69 0 1
1
end_operator
begin_operator
move k-m6 k-m3 k-m5 k-m4 s7 d-p1 d-m1
1
0 7
2
0 87 -1 0
0 69 0 1
1
end_operator
begin_operator
move k-m6 k-m3 k-m6 k-m2 s2 d-p0 d-p1
1
0 2
2
0 91 -1 0
0 69 0 1
1
end_operator
begin_operator
move k-m6 k-m3 k-m6 k-m4 s6 d-p0 d-m1
1
0 6
2
0 69 0 1
0 49 -1 0
1
end_operator
begin_operator
move k-m6 k-m3 k-m7 k-m2 s3 d-m1 d-p1
1
0 3
2
0 69 0 1
0 51 -1 0
1
end_operator
begin_operator
move k-m6 k-m3 k-m7 k-m3 s4 d-m1 d-p0
1
0 4
2
0 69 0 1
0 35 -1 0
1
end_operator
begin_operator
move k-m6 k-m3 k-m7 k-m4 s5 d-m1 d-m1
1
0 5
2
0 69 0 1
0 13 -1 0
1
end_operator
begin_operator
move k-m6 k-m4 k-m5 k-m3 s1 d-p1 d-p1
1
0 1
2
0 105 -1 0
0 49 0 1
1
end_operator
begin_operator
move k-m6 k-m4 k-m5 k-m4 s0 d-p1 d-p0
1
0 0
2
0 87 -1 0
0 49 0 1
1
end_operator
begin_operator
move k-m6 k-m4 k-m5 k-m5 s7 d-p1 d-m1
1
0 7
2
0 50 -1 0
0 49 0 1
1
end_operator
begin_operator
move k-m6 k-m4 k-m6 k-m3 s2 d-p0 d-p1
1
0 2
2
0 69 -1 0
0 49 0 1
1
end_operator
begin_operator
move k-m6 k-m4 k-m6 k-m5 s6 d-p0 d-m1
1
0 6
2
0 49 0 1
0 31 -1 0
1
end_operator
begin_operator
move k-m6 k-m4 k-m7 k-m3 s3 d-m1 d-p1
1
0 3
2
0 49 0 1
0 35 -1 0
1
end_operator
begin_operator
move k-m6 k-m4 k-m7 k-m4 s4 d-m1 d-p0
1
0 4
2
0 49 0 1
0 13 -1 0
1
end_operator
begin_operator
move k-m6 k-m5 k-m5 k-m4 s1 d-p1 d-p1
1
0 1
2
0 87 -1 0
0 31 0 1
1
end_operator
begin_operator
move k-m6 k-m5 k-m5 k-m5 s0 d-p1 d-p0
1
0 0
2
0 50 -1 0
0 31 0 1
1
end_operator
begin_operator
move k-m6 k-m5 k-m5 k-m6 s7 d-p1 d-m1
1
0 7
2
0 30 -1 0
0 31 0 1
1
end_operator
begin_operator
move k-m6 k-m5 k-m6 k-m4 s2 d-p0 d-p1
1
0 2
2
0 49 -1 0
0 31 0 1
1
end_operator
begin_operator
move k-m6 k-m5 k-m7 k-m4 s3 d-m1 d-p1
1
0 3
2
0 31 0 1
0 13 -1 0
1
end_operator
begin_operator
move k-m6 k-p0 k-m5 k-m1 s7 d-p1 d-m1
1
0 7
2
0 137 -1 0
0 111 0 1
1
end_operator
begin_operator
move k-m6 k-p0 k-m5 k-p0 s0 d-p1 d-p0
1
0 0
2
0 146 -1 0
0 111 0 1
1
end_operator
begin_operator
move k-m6 k-p0 k-m5 k-p1 s1 d-p1 d-p1
1
0 1
2
0 150 -1 0
0 111 0 1
1
end_operator
begin_operator
move k-m6 k-p0 k-m6 k-m1 s6 d-p0 d-m1
1
0 6
2
0 107 -1 0
0 111 0 1
1
end_operator
begin_operator
move k-m6 k-p0 k-m6 k-p1 s2 d-p0 d-p1
1
0 2
2
0 111 0 1
0 110 -1 0
1
end_operator
begin_operator
move k-m6 k-p0 k-m7 k-m1 s5 d-m1 d-m1
1
0 5
2
0 111 0 1
0 70 -1 0
1
end_operator
begin_operator
move k-m6 k-p0 k-m7 k-p0 s4 d-m1 d-p0
1
0 4
2
0 111 0 1
0 73 -1 0
1
end_operator
begin_operator
move k-m6 k-p0 k-m7 k-p1 s3 d-m1 d-p1
1
0 3
2
0 111 0 1
0 72 -1 0
1
end_operator
begin_operator
move k-m6 k-p1 k-m5 k-p0 s7 d-p1 d-m1
1
0 7
2
0 146 -1 0
0 110 0 1
1
end_operator
begin_operator
move k-m6 k-p1 k-m5 k-p1 s0 d-p1 d-p0
1
0 0
2
0 150 -1 0
0 110 0 1
1
end_operator
begin_operator
move k-m6 k-p1 k-m5 k-p2 s1 d-p1 d-p1
1
0 1
2
0 151 -1 0
0 110 0 1
1
end_operator
begin_operator
move k-m6 k-p1 k-m6 k-p0 s6 d-p0 d-m1
1
0 6
2
0 111 -1 0
0 110 0 1
1
end_operator
begin_operator
move k-m6 k-p1 k-m6 k-p2 s2 d-p0 d-p1
1
0 2
2
0 110 0 1
0 92 -1 0
1
end_operator
begin_operator
move k-m6 k-p1 k-m7 k-p0 s5 d-m1 d-m1
1
0 5
2
0 110 0 1
0 73 -1 0
1
end_operator
begin_operator
move k-m6 k-p1 k-m7 k-p1 s4 d-m1 d-p0
1
0 4
2
0 110 0 1
0 72 -1 0
1
end_operator
begin_operator
move k-m6 k-p1 k-m7 k-p2 s3 d-m1 d-p1
1
0 3
2
0 110 0 1
0 54 -1 0
1
end_operator
begin_operator
move k-m6 k-p2 k-m5 k-p1 s7 d-p1 d-m1
1
0 7
2
0 150 -1 0
0 92 0 1
1
end_operator
begin_operator
move k-m6 k-p2 k-m5 k-p2 s0 d-p1 d-p0
1
0 0
2
0 151 -1 0
0 92 0 1
1
end_operator
begin_operator
move k-m6 k-p2 k-m5 k-p3 s1 d-p1 d-p1
1
0 1
2
0 108 -1 0
0 92 0 1
1
end_operator
begin_operator
move k-m6 k-p2 k-m6 k-p1 s6 d-p0 d-m1
1
0 6
2
0 110 -1 0
0 92 0 1
1
end_operator
begin_operator
move k-m6 k-p2 k-m6 k-p3 s2 d-p0 d-p1
1
0 2
2
0 92 0 1
0 71 -1 0
1
end_operator
begin_operator
move k-m6 k-p2 k-m7 k-p1 s5 d-m1 d-m1
1
0 5
2
0 92 0 1
0 72 -1 0
1
end_operator
begin_operator
move k-m6 k-p2 k-m7 k-p2 s4 d-m1 d-p0
1
0 4
2
0 92 0 1
0 54 -1 0
1
end_operator
begin_operator
move k-m6 k-p2 k-m7 k-p3 s3 d-m1 d-p1
1
0 3
2
0 92 0 1
0 36 -1 0
1
end_operator
begin_operator
move k-m6 k-p3 k-m5 k-p2 s7 d-p1 d-m1
1
0 7
2
0 151 -1 0
0 71 0 1
1
end_operator
begin_operator
move k-m6 k-p3 k-m5 k-p3 s0 d-p1 d-p0
1
0 0
2
0 108 -1 0
0 71 0 1
1
end_operator
begin_operator
move k-m6 k-p3 k-m5 k-p4 s1 d-p1 d-p1
1
0 1
2
0 90 -1 0
0 71 0 1
1
end_operator
begin_operator
move k-m6 k-p3 k-m6 k-p2 s6 d-p0 d-m1
1
0 6
2
0 92 -1 0
0 71 0 1
1
end_operator
begin_operator
move k-m6 k-p3 k-m6 k-p4 s2 d-p0 d-p1
1
0 2
2
0 71 0 1
0 52 -1 0
1
end_operator
begin_operator
move k-m6 k-p3 k-m7 k-p2 s5 d-m1 d-m1
1
0 5
2
0 71 0 1
0 54 -1 0
1
end_operator
begin_operator
move k-m6 k-p3 k-m7 k-p3 s4 d-m1 d-p0
1
0 4
2
0 71 0 1
0 36 -1 0
1
end_operator
begin_operator
move k-m6 k-p3 k-m7 k-p4 s3 d-m1 d-p1
1
0 3
2
0 71 0 1
0 17 -1 0
1
end_operator
begin_operator
move k-m6 k-p4 k-m5 k-p3 s7 d-p1 d-m1
1
0 7
2
0 108 -1 0
0 52 0 1
1
end_operator
begin_operator
move k-m6 k-p4 k-m5 k-p4 s0 d-p1 d-p0
1
0 0
2
0 90 -1 0
0 52 0 1
1
end_operator
begin_operator
move k-m6 k-p4 k-m5 k-p5 s1 d-p1 d-p1
1
0 1
2
0 53 -1 0
0 52 0 1
1
end_operator
begin_operator
move k-m6 k-p4 k-m6 k-p3 s6 d-p0 d-m1
1
0 6
2
0 71 -1 0
0 52 0 1
1
end_operator
begin_operator
move k-m6 k-p4 k-m6 k-p5 s2 d-p0 d-p1
1
0 2
2
0 52 0 1
0 34 -1 0
1
end_operator
begin_operator
move k-m6 k-p4 k-m7 k-p3 s5 d-m1 d-m1
1
0 5
2
0 52 0 1
0 36 -1 0
1
end_operator
begin_operator
move k-m6 k-p4 k-m7 k-p4 s4 d-m1 d-p0
1
0 4
2
0 52 0 1
0 17 -1 0
1
end_operator
begin_operator
move k-m6 k-p5 k-m5 k-p4 s7 d-p1 d-m1
1
0 7
2
0 90 -1 0
0 34 0 1
1
end_operator
begin_operator
move k-m6 k-p5 k-m5 k-p5 s0 d-p1 d-p0
1
0 0
2
0 53 -1 0
0 34 0 1
1
end_operator
begin_operator
move k-m6 k-p5 k-m5 k-p6 s1 d-p1 d-p1
1
0 1
2
0 33 -1 0
0 34 0 1
1
end_operator
begin_operator
move k-m6 k-p5 k-m6 k-p4 s6 d-p0 d-m1
1
0 6
2
0 52 -1 0
0 34 0 1
1
end_operator
begin_operator
move k-m6 k-p5 k-m7 k-p4 s5 d-m1 d-m1
1
0 5
2
0 34 0 1
0 17 -1 0
1
end_operator
begin_operator
move k-m7 k-m1 k-m6 k-m1 s0 d-p1 d-p0
1
0 0
2
0 107 -1 0
0 70 0 1
1
end_operator
begin_operator
move k-m7 k-m1 k-m6 k-m2 s7 d-p1 d-m1
1
0 7
2
0 91 -1 0
0 70 0 1
1
end_operator
begin_operator
move k-m7 k-m1 k-m6 k-p0 s1 d-p1 d-p1
1
0 1
2
0 111 -1 0
0 70 0 1
1
end_operator
begin_operator
move k-m7 k-m1 k-m7 k-m2 s6 d-p0 d-m1
1
0 6
2
0 70 0 1
0 51 -1 0
1
end_operator
begin_operator
move k-m7 k-m1 k-m7 k-p0 s2 d-p0 d-p1
1
0 2
2
0 70 0 1
0 73 -1 0
1
end_operator
begin_operator
move k-m7 k-m1 k-m8 k-m1 s4 d-m1 d-p0
1
0 4
2
0 70 0 1
0 14 -1 0
1
end_operator
begin_operator
move k-m7 k-m1 k-m8 k-p0 s3 d-m1 d-p1
1
0 3
2
0 70 0 1
0 16 -1 0
1
end_operator
begin_operator
move k-m7 k-m2 k-m6 k-m1 s1 d-p1 d-p1
1
0 1
2
0 107 -1 0
0 51 0 1
1
end_operator
begin_operator
move k-m7 k-m2 k-m6 k-m2 s0 d-p1 d-p0
1
0 0
2
0 91 -1 0
0 51 0 1
1
end_operator
begin_operator
move k-m7 k-m2 k-m6 k-m3 s7 d-p1 d-m1
1
0 7
2
0 69 -1 0
0 51 0 1
1
end_operator
begin_operator
move k-m7 k-m2 k-m7 k-m1 s2 d-p0 d-p1
1
0 2
2
0 70 -1 0
0 51 0 1
1
end_operator
begin_operator
move k-m7 k-m2 k-m7 k-m3 s6 d-p0 d-m1
1
0 6
2
0 51 0 1
0 35 -1 0
1
end_operator
begin_operator
move k-m7 k-m2 k-m8 k-m1 s3 d-m1 d-p1
1
0 3
2
0 51 0 1
0 14 -1 0
1
end_operator
begin_operator
move k-m7 k-m3 k-m6 k-m2 s1 d-p1 d-p1
1
0 1
2
0 91 -1 0
0 35 0 1
1
end_operator
begin_operator
move k-m7 k-m3 k-m6 k-m3 s0 d-p1 d-p0
1
0 0
2
0 69 -1 0
0 35 0 1
1
end_operator
begin_operator
move k-m7 k-m3 k-m6 k-m4 s7 d-p1 d-m1
1
0 7
2
0 49 -1 0
0 35 0 1
1
end_operator
begin_operator
move k-m7 k-m3 k-m7 k-m2 s2 d-p0 d-p1
1
0 2
2
0 51 -1 0
0 35 0 1
1
end_operator
begin_operator
move k-m7 k-m3 k-m7 k-m4 s6 d-p0 d-m1
1
0 6
2
0 35 0 1
0 13 -1 0
1
end_operator
begin_operator
move k-m7 k-m4 k-m6 k-m3 s1 d-p1 d-p1
1
0 1
2
0 69 -1 0
0 13 0 1
1
end_operator
begin_operator
move k-m7 k-m4 k-m6 k-m4 s0 d-p1 d-p0
1
0 0
2
0 49 -1 0
0 13 0 1
1
end_operator
begin_operator
move k-m7 k-m4 k-m6 k-m5 s7 d-p1 d-m1
1
0 7
2
0 31 -1 0
0 13 0 1
1
end_operator
begin_operator
move k-m7 k-m4 k-m7 k-m3 s2 d-p0 d-p1
1
0 2
2
0 35 -1 0
0 13 0 1
1
end_operator
begin_operator
move k-m7 k-p0 k-m6 k-m1 s7 d-p1 d-m1
1
0 7
2
0 107 -1 0
0 73 0 1
1
end_operator
begin_operator
move k-m7 k-p0 k-m6 k-p0 s0 d-p1 d-p0
1
0 0
2
0 111 -1 0
0 73 0 1
1
end_operator
begin_operator
move k-m7 k-p0 k-m6 k-p1 s1 d-p1 d-p1
1
0 1
2
0 110 -1 0
0 73 0 1
1
end_operator
begin_operator
move k-m7 k-p0 k-m7 k-m1 s6 d-p0 d-m1
1
0 6
2
0 70 -1 0
0 73 0 1
1
end_operator
begin_operator
move k-m7 k-p0 k-m7 k-p1 s2 d-p0 d-p1
1
0 2
2
0 73 0 1
0 72 -1 0
1
end_operator
begin_operator
move k-m7 k-p0 k-m8 k-m1 s5 d-m1 d-m1
1
0 5
2
0 73 0 1
0 14 -1 0
1
end_operator
begin_operator
move k-m7 k-p0 k-m8 k-p0 s4 d-m1 d-p0
1
0 4
2
0 73 0 1
0 16 -1 0
1
end_operator
begin_operator
move k-m7 k-p0 k-m8 k-p1 s3 d-m1 d-p1
1
0 3
2
0 73 0 1
0 15 -1 0
1
end_operator
begin_operator
move k-m7 k-p1 k-m6 k-p0 s7 d-p1 d-m1
1
0 7
2
0 111 -1 0
0 72 0 1
1
end_operator
begin_operator
move k-m7 k-p1 k-m6 k-p1 s0 d-p1 d-p0
1
0 0
2
0 110 -1 0
0 72 0 1
1
end_operator
begin_operator
move k-m7 k-p1 k-m6 k-p2 s1 d-p1 d-p1
1
0 1
2
0 92 -1 0
0 72 0 1
1
end_operator
begin_operator
move k-m7 k-p1 k-m7 k-p0 s6 d-p0 d-m1
1
0 6
2
0 73 -1 0
0 72 0 1
1
end_operator
begin_operator
move k-m7 k-p1 k-m7 k-p2 s2 d-p0 d-p1
1
0 2
2
0 72 0 1
0 54 -1 0
1
end_operator
begin_operator
move k-m7 k-p1 k-m8 k-p0 s5 d-m1 d-m1
1
0 5
2
0 72 0 1
0 16 -1 0
1
end_operator
begin_operator
move k-m7 k-p1 k-m8 k-p1 s4 d-m1 d-p0
1
0 4
2
0 72 0 1
0 15 -1 0
1
end_operator
begin_operator
move k-m7 k-p2 k-m6 k-p1 s7 d-p1 d-m1
1
0 7
2
0 110 -1 0
0 54 0 1
1
end_operator
begin_operator
move k-m7 k-p2 k-m6 k-p2 s0 d-p1 d-p0
1
0 0
2
0 92 -1 0
0 54 0 1
1
end_operator
begin_operator
move k-m7 k-p2 k-m6 k-p3 s1 d-p1 d-p1
1
0 1
2
0 71 -1 0
0 54 0 1
1
end_operator
begin_operator
move k-m7 k-p2 k-m7 k-p1 s6 d-p0 d-m1
1
0 6
2
0 72 -1 0
0 54 0 1
1
end_operator
begin_operator
move k-m7 k-p2 k-m7 k-p3 s2 d-p0 d-p1
1
0 2
2
0 54 0 1
0 36 -1 0
1
end_operator
begin_operator
move k-m7 k-p2 k-m8 k-p1 s5 d-m1 d-m1
1
0 5
2
0 54 0 1
0 15 -1 0
1
end_operator
begin_operator
move k-m7 k-p3 k-m6 k-p2 s7 d-p1 d-m1
1
0 7
2
0 92 -1 0
0 36 0 1
1
end_operator
begin_operator
move k-m7 k-p3 k-m6 k-p3 s0 d-p1 d-p0
1
0 0
2
0 71 -1 0
0 36 0 1
1
end_operator
begin_operator
move k-m7 k-p3 k-m6 k-p4 s1 d-p1 d-p1
1
0 1
2
0 52 -1 0
0 36 0 1
1
end_operator
begin_operator
move k-m7 k-p3 k-m7 k-p2 s6 d-p0 d-m1
1
0 6
2
0 54 -1 0
0 36 0 1
1
end_operator
begin_operator
move k-m7 k-p3 k-m7 k-p4 s2 d-p0 d-p1
1
0 2
2
0 36 0 1
0 17 -1 0
1
end_operator
begin_operator
move k-m7 k-p4 k-m6 k-p3 s7 d-p1 d-m1
1
0 7
2
0 71 -1 0
0 17 0 1
1
end_operator
begin_operator
move k-m7 k-p4 k-m6 k-p4 s0 d-p1 d-p0
1
0 0
2
0 52 -1 0
0 17 0 1
1
end_operator
begin_operator
move k-m7 k-p4 k-m6 k-p5 s1 d-p1 d-p1
1
0 1
2
0 34 -1 0
0 17 0 1
1
end_operator
begin_operator
move k-m7 k-p4 k-m7 k-p3 s6 d-p0 d-m1
1
0 6
2
0 36 -1 0
0 17 0 1
1
end_operator
begin_operator
move k-m8 k-m1 k-m7 k-m1 s0 d-p1 d-p0
1
0 0
2
0 70 -1 0
0 14 0 1
1
end_operator
begin_operator
move k-m8 k-m1 k-m7 k-m2 s7 d-p1 d-m1
1
0 7
2
0 51 -1 0
0 14 0 1
1
end_operator
begin_operator
move k-m8 k-m1 k-m7 k-p0 s1 d-p1 d-p1
1
0 1
2
0 73 -1 0
0 14 0 1
1
end_operator
begin_operator
move k-m8 k-m1 k-m8 k-p0 s2 d-p0 d-p1
1
0 2
2
0 14 0 1
0 16 -1 0
1
end_operator
begin_operator
move k-m8 k-p0 k-m7 k-m1 s7 d-p1 d-m1
1
0 7
2
0 70 -1 0
0 16 0 1
1
end_operator
begin_operator
move k-m8 k-p0 k-m7 k-p0 s0 d-p1 d-p0
1
0 0
2
0 73 -1 0
0 16 0 1
1
end_operator
begin_operator
move k-m8 k-p0 k-m7 k-p1 s1 d-p1 d-p1
1
0 1
2
0 72 -1 0
0 16 0 1
1
end_operator
begin_operator
move k-m8 k-p0 k-m8 k-m1 s6 d-p0 d-m1
1
0 6
2
0 14 -1 0
0 16 0 1
1
end_operator
begin_operator
move k-m8 k-p0 k-m8 k-p1 s2 d-p0 d-p1
1
0 2
2
0 16 0 1
0 15 -1 0
1
end_operator
begin_operator
move k-m8 k-p1 k-m7 k-p0 s7 d-p1 d-m1
1
0 7
2
0 73 -1 0
0 15 0 1
1
end_operator
begin_operator
move k-m8 k-p1 k-m7 k-p1 s0 d-p1 d-p0
1
0 0
2
0 72 -1 0
0 15 0 1
1
end_operator
begin_operator
move k-m8 k-p1 k-m7 k-p2 s1 d-p1 d-p1
1
0 1
2
0 54 -1 0
0 15 0 1
1
end_operator
begin_operator
move k-m8 k-p1 k-m8 k-p0 s6 d-p0 d-m1
1
0 6
2
0 16 -1 0
0 15 0 1
1
end_operator
begin_operator
move k-p0 k-m3 k-m1 k-m4 s5 d-m1 d-m1
1
0 5
2
0 130 -1 0
0 8 0 1
1
end_operator
begin_operator
move k-p0 k-m3 k-p0 k-m4 s6 d-p0 d-m1
1
0 6
2
0 8 0 1
0 134 -1 0
1
end_operator
begin_operator
move k-p0 k-m3 k-p1 k-m4 s7 d-p1 d-m1
1
0 7
2
0 8 0 1
0 138 -1 0
1
end_operator
begin_operator
move k-p0 k-m4 k-m1 k-m4 s4 d-m1 d-p0
1
0 4
2
0 130 -1 0
0 134 0 1
1
end_operator
begin_operator
move k-p0 k-m4 k-m1 k-m5 s5 d-m1 d-m1
1
0 5
2
0 131 -1 0
0 134 0 1
1
end_operator
begin_operator
move k-p0 k-m4 k-p0 k-m3 s2 d-p0 d-p1
1
0 2
2
0 8 -1 0
0 134 0 1
1
end_operator
begin_operator
move k-p0 k-m4 k-p0 k-m5 s6 d-p0 d-m1
1
0 6
2
0 134 0 1
0 135 -1 0
1
end_operator
begin_operator
move k-p0 k-m4 k-p1 k-m4 s0 d-p1 d-p0
1
0 0
2
0 134 0 1
0 138 -1 0
1
end_operator
begin_operator
move k-p0 k-m4 k-p1 k-m5 s7 d-p1 d-m1
1
0 7
2
0 134 0 1
0 139 -1 0
1
end_operator
begin_operator
move k-p0 k-m5 k-m1 k-m4 s3 d-m1 d-p1
1
0 3
2
0 130 -1 0
0 135 0 1
1
end_operator
begin_operator
move k-p0 k-m5 k-m1 k-m5 s4 d-m1 d-p0
1
0 4
2
0 131 -1 0
0 135 0 1
1
end_operator
begin_operator
move k-p0 k-m5 k-m1 k-m6 s5 d-m1 d-m1
1
0 5
2
0 101 -1 0
0 135 0 1
1
end_operator
begin_operator
move k-p0 k-m5 k-p0 k-m4 s2 d-p0 d-p1
1
0 2
2
0 134 -1 0
0 135 0 1
1
end_operator
begin_operator
move k-p0 k-m5 k-p0 k-m6 s6 d-p0 d-m1
1
0 6
2
0 135 0 1
0 113 -1 0
1
end_operator
begin_operator
move k-p0 k-m5 k-p1 k-m4 s1 d-p1 d-p1
1
0 1
2
0 135 0 1
0 138 -1 0
1
end_operator
begin_operator
move k-p0 k-m5 k-p1 k-m5 s0 d-p1 d-p0
1
0 0
2
0 135 0 1
0 139 -1 0
1
end_operator
begin_operator
move k-p0 k-m5 k-p1 k-m6 s7 d-p1 d-m1
1
0 7
2
0 135 0 1
0 112 -1 0
1
end_operator
begin_operator
move k-p0 k-m6 k-m1 k-m5 s3 d-m1 d-p1
1
0 3
2
0 131 -1 0
0 113 0 1
1
end_operator
begin_operator
move k-p0 k-m6 k-m1 k-m6 s4 d-m1 d-p0
1
0 4
2
0 101 -1 0
0 113 0 1
1
end_operator
begin_operator
move k-p0 k-m6 k-m1 k-m7 s5 d-m1 d-m1
1
0 5
2
0 65 -1 0
0 113 0 1
1
end_operator
begin_operator
move k-p0 k-m6 k-p0 k-m5 s2 d-p0 d-p1
1
0 2
2
0 135 -1 0
0 113 0 1
1
end_operator
begin_operator
move k-p0 k-m6 k-p0 k-m7 s6 d-p0 d-m1
1
0 6
2
0 113 0 1
0 75 -1 0
1
end_operator
begin_operator
move k-p0 k-m6 k-p1 k-m5 s1 d-p1 d-p1
1
0 1
2
0 113 0 1
0 139 -1 0
1
end_operator
begin_operator
move k-p0 k-m6 k-p1 k-m6 s0 d-p1 d-p0
1
0 0
2
0 113 0 1
0 112 -1 0
1
end_operator
begin_operator
move k-p0 k-m6 k-p1 k-m7 s7 d-p1 d-m1
1
0 7
2
0 113 0 1
0 74 -1 0
1
end_operator
begin_operator
move k-p0 k-m7 k-m1 k-m6 s3 d-m1 d-p1
1
0 3
2
0 101 -1 0
0 75 0 1
1
end_operator
begin_operator
move k-p0 k-m7 k-m1 k-m7 s4 d-m1 d-p0
1
0 4
2
0 65 -1 0
0 75 0 1
1
end_operator
begin_operator
move k-p0 k-m7 k-m1 k-m8 s5 d-m1 d-m1
1
0 5
2
0 9 -1 0
0 75 0 1
1
end_operator
begin_operator
move k-p0 k-m7 k-p0 k-m6 s2 d-p0 d-p1
1
0 2
2
0 113 -1 0
0 75 0 1
1
end_operator
begin_operator
move k-p0 k-m7 k-p0 k-m8 s6 d-p0 d-m1
1
0 6
2
0 75 0 1
0 21 -1 0
1
end_operator
begin_operator
move k-p0 k-m7 k-p1 k-m6 s1 d-p1 d-p1
1
0 1
2
0 75 0 1
0 112 -1 0
1
end_operator
begin_operator
move k-p0 k-m7 k-p1 k-m7 s0 d-p1 d-p0
1
0 0
2
0 75 0 1
0 74 -1 0
1
end_operator
begin_operator
move k-p0 k-m7 k-p1 k-m8 s7 d-p1 d-m1
1
0 7
2
0 75 0 1
0 20 -1 0
1
end_operator
begin_operator
move k-p0 k-m8 k-m1 k-m7 s3 d-m1 d-p1
1
0 3
2
0 65 -1 0
0 21 0 1
1
end_operator
begin_operator
move k-p0 k-m8 k-m1 k-m8 s4 d-m1 d-p0
1
0 4
2
0 9 -1 0
0 21 0 1
1
end_operator
begin_operator
move k-p0 k-m8 k-p0 k-m7 s2 d-p0 d-p1
1
0 2
2
0 75 -1 0
0 21 0 1
1
end_operator
begin_operator
move k-p0 k-m8 k-p1 k-m7 s1 d-p1 d-p1
1
0 1
2
0 21 0 1
0 74 -1 0
1
end_operator
begin_operator
move k-p0 k-m8 k-p1 k-m8 s0 d-p1 d-p0
1
0 0
2
0 21 0 1
0 20 -1 0
1
end_operator
begin_operator
move k-p0 k-p3 k-m1 k-p4 s3 d-m1 d-p1
1
0 3
2
0 162 -1 0
0 6 0 1
1
end_operator
begin_operator
move k-p0 k-p3 k-p0 k-p4 s2 d-p0 d-p1
1
0 2
2
0 6 0 1
0 171 -1 0
1
end_operator
begin_operator
move k-p0 k-p3 k-p1 k-p4 s1 d-p1 d-p1
1
0 1
2
0 6 0 1
0 174 -1 0
1
end_operator
begin_operator
move k-p0 k-p4 k-m1 k-p4 s4 d-m1 d-p0
1
0 4
2
0 162 -1 0
0 171 0 1
1
end_operator
begin_operator
move k-p0 k-p4 k-m1 k-p5 s3 d-m1 d-p1
1
0 3
2
0 163 -1 0
0 171 0 1
1
end_operator
begin_operator
move k-p0 k-p4 k-p0 k-p3 s6 d-p0 d-m1
1
0 6
2
0 6 -1 0
0 171 0 1
1
end_operator
begin_operator
move k-p0 k-p4 k-p0 k-p5 s2 d-p0 d-p1
1
0 2
2
0 171 0 1
0 172 -1 0
1
end_operator
begin_operator
move k-p0 k-p4 k-p1 k-p4 s0 d-p1 d-p0
1
0 0
2
0 171 0 1
0 174 -1 0
1
end_operator
begin_operator
move k-p0 k-p4 k-p1 k-p5 s1 d-p1 d-p1
1
0 1
2
0 171 0 1
0 175 -1 0
1
end_operator
begin_operator
move k-p0 k-p5 k-m1 k-p4 s5 d-m1 d-m1
1
0 5
2
0 162 -1 0
0 172 0 1
1
end_operator
begin_operator
move k-p0 k-p5 k-m1 k-p5 s4 d-m1 d-p0
1
0 4
2
0 163 -1 0
0 172 0 1
1
end_operator
begin_operator
move k-p0 k-p5 k-m1 k-p6 s3 d-m1 d-p1
1
0 3
2
0 103 -1 0
0 172 0 1
1
end_operator
begin_operator
move k-p0 k-p5 k-p0 k-p4 s6 d-p0 d-m1
1
0 6
2
0 171 -1 0
0 172 0 1
1
end_operator
begin_operator
move k-p0 k-p5 k-p0 k-p6 s2 d-p0 d-p1
1
0 2
2
0 172 0 1
0 116 -1 0
1
end_operator
begin_operator
move k-p0 k-p5 k-p1 k-p4 s7 d-p1 d-m1
1
0 7
2
0 172 0 1
0 174 -1 0
1
end_operator
begin_operator
move k-p0 k-p5 k-p1 k-p5 s0 d-p1 d-p0
1
0 0
2
0 172 0 1
0 175 -1 0
1
end_operator
begin_operator
move k-p0 k-p5 k-p1 k-p6 s1 d-p1 d-p1
1
0 1
2
0 172 0 1
0 115 -1 0
1
end_operator
begin_operator
move k-p0 k-p6 k-m1 k-p5 s5 d-m1 d-m1
1
0 5
2
0 163 -1 0
0 116 0 1
1
end_operator
begin_operator
move k-p0 k-p6 k-m1 k-p6 s4 d-m1 d-p0
1
0 4
2
0 103 -1 0
0 116 0 1
1
end_operator
begin_operator
move k-p0 k-p6 k-m1 k-p7 s3 d-m1 d-p1
1
0 3
2
0 67 -1 0
0 116 0 1
1
end_operator
begin_operator
move k-p0 k-p6 k-p0 k-p5 s6 d-p0 d-m1
1
0 6
2
0 172 -1 0
0 116 0 1
1
end_operator
begin_operator
move k-p0 k-p6 k-p0 k-p7 s2 d-p0 d-p1
1
0 2
2
0 116 0 1
0 78 -1 0
1
end_operator
begin_operator
move k-p0 k-p6 k-p1 k-p5 s7 d-p1 d-m1
1
0 7
2
0 116 0 1
0 175 -1 0
1
end_operator
begin_operator
move k-p0 k-p6 k-p1 k-p6 s0 d-p1 d-p0
1
0 0
2
0 116 0 1
0 115 -1 0
1
end_operator
begin_operator
move k-p0 k-p6 k-p1 k-p7 s1 d-p1 d-p1
1
0 1
2
0 116 0 1
0 77 -1 0
1
end_operator
begin_operator
move k-p0 k-p7 k-m1 k-p6 s5 d-m1 d-m1
1
0 5
2
0 103 -1 0
0 78 0 1
1
end_operator
begin_operator
move k-p0 k-p7 k-m1 k-p7 s4 d-m1 d-p0
1
0 4
2
0 67 -1 0
0 78 0 1
1
end_operator
begin_operator
move k-p0 k-p7 k-m1 k-p8 s3 d-m1 d-p1
1
0 3
2
0 10 -1 0
0 78 0 1
1
end_operator
begin_operator
move k-p0 k-p7 k-p0 k-p6 s6 d-p0 d-m1
1
0 6
2
0 116 -1 0
0 78 0 1
1
end_operator
begin_operator
move k-p0 k-p7 k-p0 k-p8 s2 d-p0 d-p1
1
0 2
2
0 78 0 1
0 19 -1 0
1
end_operator
begin_operator
move k-p0 k-p7 k-p1 k-p6 s7 d-p1 d-m1
1
0 7
2
0 78 0 1
0 115 -1 0
1
end_operator
begin_operator
move k-p0 k-p7 k-p1 k-p7 s0 d-p1 d-p0
1
0 0
2
0 78 0 1
0 77 -1 0
1
end_operator
begin_operator
move k-p0 k-p7 k-p1 k-p8 s1 d-p1 d-p1
1
0 1
2
0 78 0 1
0 18 -1 0
1
end_operator
begin_operator
move k-p0 k-p8 k-m1 k-p7 s5 d-m1 d-m1
1
0 5
2
0 67 -1 0
0 19 0 1
1
end_operator
begin_operator
move k-p0 k-p8 k-m1 k-p8 s4 d-m1 d-p0
1
0 4
2
0 10 -1 0
0 19 0 1
1
end_operator
begin_operator
move k-p0 k-p8 k-p0 k-p7 s6 d-p0 d-m1
1
0 6
2
0 78 -1 0
0 19 0 1
1
end_operator
begin_operator
move k-p0 k-p8 k-p1 k-p7 s7 d-p1 d-m1
1
0 7
2
0 19 0 1
0 77 -1 0
1
end_operator
begin_operator
move k-p0 k-p8 k-p1 k-p8 s0 d-p1 d-p0
1
0 0
2
0 19 0 1
0 18 -1 0
1
end_operator
begin_operator
move k-p1 k-m4 k-p0 k-m3 s3 d-m1 d-p1
1
0 3
2
0 8 -1 0
0 138 0 1
1
end_operator
begin_operator
move k-p1 k-m4 k-p0 k-m4 s4 d-m1 d-p0
1
0 4
2
0 134 -1 0
0 138 0 1
1
end_operator
begin_operator
move k-p1 k-m4 k-p0 k-m5 s5 d-m1 d-m1
1
0 5
2
0 135 -1 0
0 138 0 1
1
end_operator
begin_operator
move k-p1 k-m4 k-p1 k-m5 s6 d-p0 d-m1
1
0 6
2
0 138 0 1
0 139 -1 0
1
end_operator
begin_operator
move k-p1 k-m4 k-p2 k-m4 s0 d-p1 d-p0
1
0 0
2
0 138 0 1
0 141 -1 0
1
end_operator
begin_operator
move k-p1 k-m4 k-p2 k-m5 s7 d-p1 d-m1
1
0 7
2
0 138 0 1
0 140 -1 0
1
end_operator
begin_operator
move k-p1 k-m5 k-p0 k-m4 s3 d-m1 d-p1
1
0 3
2
0 134 -1 0
0 139 0 1
1
end_operator
begin_operator
move k-p1 k-m5 k-p0 k-m5 s4 d-m1 d-p0
1
0 4
2
0 135 -1 0
0 139 0 1
1
end_operator
begin_operator
move k-p1 k-m5 k-p0 k-m6 s5 d-m1 d-m1
1
0 5
2
0 113 -1 0
0 139 0 1
1
end_operator
begin_operator
move k-p1 k-m5 k-p1 k-m4 s2 d-p0 d-p1
1
0 2
2
0 138 -1 0
0 139 0 1
1
end_operator
begin_operator
move k-p1 k-m5 k-p1 k-m6 s6 d-p0 d-m1
1
0 6
2
0 139 0 1
0 112 -1 0
1
end_operator
begin_operator
move k-p1 k-m5 k-p2 k-m4 s1 d-p1 d-p1
1
0 1
2
0 139 0 1
0 141 -1 0
1
end_operator
begin_operator
move k-p1 k-m5 k-p2 k-m5 s0 d-p1 d-p0
1
0 0
2
0 139 0 1
0 140 -1 0
1
end_operator
begin_operator
move k-p1 k-m5 k-p2 k-m6 s7 d-p1 d-m1
1
0 7
2
0 139 0 1
0 93 -1 0
1
end_operator
begin_operator
move k-p1 k-m6 k-p0 k-m5 s3 d-m1 d-p1
1
0 3
2
0 135 -1 0
0 112 0 1
1
end_operator
begin_operator
move k-p1 k-m6 k-p0 k-m6 s4 d-m1 d-p0
1
0 4
2
0 113 -1 0
0 112 0 1
1
end_operator
begin_operator
move k-p1 k-m6 k-p0 k-m7 s5 d-m1 d-m1
1
0 5
2
0 75 -1 0
0 112 0 1
1
end_operator
begin_operator
move k-p1 k-m6 k-p1 k-m5 s2 d-p0 d-p1
1
0 2
2
0 139 -1 0
0 112 0 1
1
end_operator
begin_operator
move k-p1 k-m6 k-p1 k-m7 s6 d-p0 d-m1
1
0 6
2
0 112 0 1
0 74 -1 0
1
end_operator
begin_operator
move k-p1 k-m6 k-p2 k-m5 s1 d-p1 d-p1
1
0 1
2
0 112 0 1
0 140 -1 0
1
end_operator
begin_operator
move k-p1 k-m6 k-p2 k-m6 s0 d-p1 d-p0
1
0 0
2
0 112 0 1
0 93 -1 0
1
end_operator
begin_operator
move k-p1 k-m6 k-p2 k-m7 s7 d-p1 d-m1
1
0 7
2
0 112 0 1
0 55 -1 0
1
end_operator
begin_operator
move k-p1 k-m7 k-p0 k-m6 s3 d-m1 d-p1
1
0 3
2
0 113 -1 0
0 74 0 1
1
end_operator
begin_operator
move k-p1 k-m7 k-p0 k-m7 s4 d-m1 d-p0
1
0 4
2
0 75 -1 0
0 74 0 1
1
end_operator
begin_operator
move k-p1 k-m7 k-p0 k-m8 s5 d-m1 d-m1
1
0 5
2
0 21 -1 0
0 74 0 1
1
end_operator
begin_operator
move k-p1 k-m7 k-p1 k-m6 s2 d-p0 d-p1
1
0 2
2
0 112 -1 0
0 74 0 1
1
end_operator
begin_operator
move k-p1 k-m7 k-p1 k-m8 s6 d-p0 d-m1
1
0 6
2
0 74 0 1
0 20 -1 0
1
end_operator
begin_operator
move k-p1 k-m7 k-p2 k-m6 s1 d-p1 d-p1
1
0 1
2
0 74 0 1
0 93 -1 0
1
end_operator
begin_operator
move k-p1 k-m7 k-p2 k-m7 s0 d-p1 d-p0
1
0 0
2
0 74 0 1
0 55 -1 0
1
end_operator
begin_operator
move k-p1 k-m8 k-p0 k-m7 s3 d-m1 d-p1
1
0 3
2
0 75 -1 0
0 20 0 1
1
end_operator
begin_operator
move k-p1 k-m8 k-p0 k-m8 s4 d-m1 d-p0
1
0 4
2
0 21 -1 0
0 20 0 1
1
end_operator
begin_operator
move k-p1 k-m8 k-p1 k-m7 s2 d-p0 d-p1
1
0 2
2
0 74 -1 0
0 20 0 1
1
end_operator
begin_operator
move k-p1 k-m8 k-p2 k-m7 s1 d-p1 d-p1
1
0 1
2
0 20 0 1
0 55 -1 0
1
end_operator
begin_operator
move k-p1 k-p4 k-p0 k-p3 s5 d-m1 d-m1
1
0 5
2
0 6 -1 0
0 174 0 1
1
end_operator
begin_operator
move k-p1 k-p4 k-p0 k-p4 s4 d-m1 d-p0
1
0 4
2
0 171 -1 0
0 174 0 1
1
end_operator
begin_operator
move k-p1 k-p4 k-p0 k-p5 s3 d-m1 d-p1
1
0 3
2
0 172 -1 0
0 174 0 1
1
end_operator
begin_operator
move k-p1 k-p4 k-p1 k-p5 s2 d-p0 d-p1
1
0 2
2
0 174 0 1
0 175 -1 0
1
end_operator
begin_operator
move k-p1 k-p4 k-p2 k-p4 s0 d-p1 d-p0
1
0 0
2
0 174 0 1
0 173 -1 0
1
end_operator
begin_operator
move k-p1 k-p4 k-p2 k-p5 s1 d-p1 d-p1
1
0 1
2
0 174 0 1
0 176 -1 0
1
end_operator
begin_operator
move k-p1 k-p5 k-p0 k-p4 s5 d-m1 d-m1
1
0 5
2
0 171 -1 0
0 175 0 1
1
end_operator
begin_operator
move k-p1 k-p5 k-p0 k-p5 s4 d-m1 d-p0
1
0 4
2
0 172 -1 0
0 175 0 1
1
end_operator
begin_operator
move k-p1 k-p5 k-p0 k-p6 s3 d-m1 d-p1
1
0 3
2
0 116 -1 0
0 175 0 1
1
end_operator
begin_operator
move k-p1 k-p5 k-p1 k-p4 s6 d-p0 d-m1
1
0 6
2
0 174 -1 0
0 175 0 1
1
end_operator
begin_operator
move k-p1 k-p5 k-p1 k-p6 s2 d-p0 d-p1
1
0 2
2
0 175 0 1
0 115 -1 0
1
end_operator
begin_operator
move k-p1 k-p5 k-p2 k-p4 s7 d-p1 d-m1
1
0 7
2
0 175 0 1
0 173 -1 0
1
end_operator
begin_operator
move k-p1 k-p5 k-p2 k-p5 s0 d-p1 d-p0
1
0 0
2
0 175 0 1
0 176 -1 0
1
end_operator
begin_operator
move k-p1 k-p5 k-p2 k-p6 s1 d-p1 d-p1
1
0 1
2
0 175 0 1
0 96 -1 0
1
end_operator
begin_operator
move k-p1 k-p6 k-p0 k-p5 s5 d-m1 d-m1
1
0 5
2
0 172 -1 0
0 115 0 1
1
end_operator
begin_operator
move k-p1 k-p6 k-p0 k-p6 s4 d-m1 d-p0
1
0 4
2
0 116 -1 0
0 115 0 1
1
end_operator
begin_operator
move k-p1 k-p6 k-p0 k-p7 s3 d-m1 d-p1
1
0 3
2
0 78 -1 0
0 115 0 1
1
end_operator
begin_operator
move k-p1 k-p6 k-p1 k-p5 s6 d-p0 d-m1
1
0 6
2
0 175 -1 0
0 115 0 1
1
end_operator
begin_operator
move k-p1 k-p6 k-p1 k-p7 s2 d-p0 d-p1
1
0 2
2
0 115 0 1
0 77 -1 0
1
end_operator
begin_operator
move k-p1 k-p6 k-p2 k-p5 s7 d-p1 d-m1
1
0 7
2
0 115 0 1
0 176 -1 0
1
end_operator
begin_operator
move k-p1 k-p6 k-p2 k-p6 s0 d-p1 d-p0
1
0 0
2
0 115 0 1
0 96 -1 0
1
end_operator
begin_operator
move k-p1 k-p6 k-p2 k-p7 s1 d-p1 d-p1
1
0 1
2
0 115 0 1
0 57 -1 0
1
end_operator
begin_operator
move k-p1 k-p7 k-p0 k-p6 s5 d-m1 d-m1
1
0 5
2
0 116 -1 0
0 77 0 1
1
end_operator
begin_operator
move k-p1 k-p7 k-p0 k-p7 s4 d-m1 d-p0
1
0 4
2
0 78 -1 0
0 77 0 1
1
end_operator
begin_operator
move k-p1 k-p7 k-p0 k-p8 s3 d-m1 d-p1
1
0 3
2
0 19 -1 0
0 77 0 1
1
end_operator
begin_operator
move k-p1 k-p7 k-p1 k-p6 s6 d-p0 d-m1
1
0 6
2
0 115 -1 0
0 77 0 1
1
end_operator
begin_operator
move k-p1 k-p7 k-p1 k-p8 s2 d-p0 d-p1
1
0 2
2
0 77 0 1
0 18 -1 0
1
end_operator
begin_operator
move k-p1 k-p7 k-p2 k-p6 s7 d-p1 d-m1
1
0 7
2
0 77 0 1
0 96 -1 0
1
end_operator
begin_operator
move k-p1 k-p7 k-p2 k-p7 s0 d-p1 d-p0
1
0 0
2
0 77 0 1
0 57 -1 0
1
end_operator
begin_operator
move k-p1 k-p8 k-p0 k-p7 s5 d-m1 d-m1
1
0 5
2
0 78 -1 0
0 18 0 1
1
end_operator
begin_operator
move k-p1 k-p8 k-p0 k-p8 s4 d-m1 d-p0
1
0 4
2
0 19 -1 0
0 18 0 1
1
end_operator
begin_operator
move k-p1 k-p8 k-p1 k-p7 s6 d-p0 d-m1
1
0 6
2
0 77 -1 0
0 18 0 1
1
end_operator
begin_operator
move k-p1 k-p8 k-p2 k-p7 s7 d-p1 d-m1
1
0 7
2
0 18 0 1
0 57 -1 0
1
end_operator
begin_operator
move k-p2 k-m2 k-p3 k-m3 s7 d-p1 d-m1
1
0 7
2
0 4 0 1
0 143 -1 0
1
end_operator
begin_operator
move k-p2 k-m4 k-p1 k-m4 s4 d-m1 d-p0
1
0 4
2
0 138 -1 0
0 141 0 1
1
end_operator
begin_operator
move k-p2 k-m4 k-p1 k-m5 s5 d-m1 d-m1
1
0 5
2
0 139 -1 0
0 141 0 1
1
end_operator
begin_operator
move k-p2 k-m4 k-p2 k-m5 s6 d-p0 d-m1
1
0 6
2
0 141 0 1
0 140 -1 0
1
end_operator
begin_operator
move k-p2 k-m4 k-p3 k-m3 s1 d-p1 d-p1
1
0 1
2
0 141 0 1
0 143 -1 0
1
end_operator
begin_operator
move k-p2 k-m4 k-p3 k-m4 s0 d-p1 d-p0
1
0 0
2
0 141 0 1
0 142 -1 0
1
end_operator
begin_operator
move k-p2 k-m4 k-p3 k-m5 s7 d-p1 d-m1
1
0 7
2
0 141 0 1
0 114 -1 0
1
end_operator
begin_operator
move k-p2 k-m5 k-p1 k-m4 s3 d-m1 d-p1
1
0 3
2
0 138 -1 0
0 140 0 1
1
end_operator
begin_operator
move k-p2 k-m5 k-p1 k-m5 s4 d-m1 d-p0
1
0 4
2
0 139 -1 0
0 140 0 1
1
end_operator
begin_operator
move k-p2 k-m5 k-p1 k-m6 s5 d-m1 d-m1
1
0 5
2
0 112 -1 0
0 140 0 1
1
end_operator
begin_operator
move k-p2 k-m5 k-p2 k-m4 s2 d-p0 d-p1
1
0 2
2
0 141 -1 0
0 140 0 1
1
end_operator
begin_operator
move k-p2 k-m5 k-p2 k-m6 s6 d-p0 d-m1
1
0 6
2
0 140 0 1
0 93 -1 0
1
end_operator
begin_operator
move k-p2 k-m5 k-p3 k-m4 s1 d-p1 d-p1
1
0 1
2
0 140 0 1
0 142 -1 0
1
end_operator
begin_operator
move k-p2 k-m5 k-p3 k-m5 s0 d-p1 d-p0
1
0 0
2
0 140 0 1
0 114 -1 0
1
end_operator
begin_operator
move k-p2 k-m5 k-p3 k-m6 s7 d-p1 d-m1
1
0 7
2
0 140 0 1
0 76 -1 0
1
end_operator
begin_operator
move k-p2 k-m6 k-p1 k-m5 s3 d-m1 d-p1
1
0 3
2
0 139 -1 0
0 93 0 1
1
end_operator
begin_operator
move k-p2 k-m6 k-p1 k-m6 s4 d-m1 d-p0
1
0 4
2
0 112 -1 0
0 93 0 1
1
end_operator
begin_operator
move k-p2 k-m6 k-p1 k-m7 s5 d-m1 d-m1
1
0 5
2
0 74 -1 0
0 93 0 1
1
end_operator
begin_operator
move k-p2 k-m6 k-p2 k-m5 s2 d-p0 d-p1
1
0 2
2
0 140 -1 0
0 93 0 1
1
end_operator
begin_operator
move k-p2 k-m6 k-p2 k-m7 s6 d-p0 d-m1
1
0 6
2
0 93 0 1
0 55 -1 0
1
end_operator
begin_operator
move k-p2 k-m6 k-p3 k-m5 s1 d-p1 d-p1
1
0 1
2
0 93 0 1
0 114 -1 0
1
end_operator
begin_operator
move k-p2 k-m6 k-p3 k-m6 s0 d-p1 d-p0
1
0 0
2
0 93 0 1
0 76 -1 0
1
end_operator
begin_operator
move k-p2 k-m6 k-p3 k-m7 s7 d-p1 d-m1
1
0 7
2
0 93 0 1
0 37 -1 0
1
end_operator
begin_operator
move k-p2 k-m7 k-p1 k-m6 s3 d-m1 d-p1
1
0 3
2
0 112 -1 0
0 55 0 1
1
end_operator
begin_operator
move k-p2 k-m7 k-p1 k-m7 s4 d-m1 d-p0
1
0 4
2
0 74 -1 0
0 55 0 1
1
end_operator
begin_operator
move k-p2 k-m7 k-p1 k-m8 s5 d-m1 d-m1
1
0 5
2
0 20 -1 0
0 55 0 1
1
end_operator
begin_operator
move k-p2 k-m7 k-p2 k-m6 s2 d-p0 d-p1
1
0 2
2
0 93 -1 0
0 55 0 1
1
end_operator
begin_operator
move k-p2 k-m7 k-p3 k-m6 s1 d-p1 d-p1
1
0 1
2
0 55 0 1
0 76 -1 0
1
end_operator
begin_operator
move k-p2 k-m7 k-p3 k-m7 s0 d-p1 d-p0
1
0 0
2
0 55 0 1
0 37 -1 0
1
end_operator
begin_operator
move k-p2 k-p2 k-p3 k-p3 s1 d-p1 d-p1
1
0 1
2
0 3 0 1
0 169 -1 0
1
end_operator
begin_operator
move k-p2 k-p4 k-p1 k-p4 s4 d-m1 d-p0
1
0 4
2
0 174 -1 0
0 173 0 1
1
end_operator
begin_operator
move k-p2 k-p4 k-p1 k-p5 s3 d-m1 d-p1
1
0 3
2
0 175 -1 0
0 173 0 1
1
end_operator
begin_operator
move k-p2 k-p4 k-p2 k-p5 s2 d-p0 d-p1
1
0 2
2
0 173 0 1
0 176 -1 0
1
end_operator
begin_operator
move k-p2 k-p4 k-p3 k-p3 s7 d-p1 d-m1
1
0 7
2
0 173 0 1
0 169 -1 0
1
end_operator
begin_operator
move k-p2 k-p4 k-p3 k-p4 s0 d-p1 d-p0
1
0 0
2
0 173 0 1
0 170 -1 0
1
end_operator
begin_operator
move k-p2 k-p4 k-p3 k-p5 s1 d-p1 d-p1
1
0 1
2
0 173 0 1
0 117 -1 0
1
end_operator
begin_operator
move k-p2 k-p5 k-p1 k-p4 s5 d-m1 d-m1
1
0 5
2
0 174 -1 0
0 176 0 1
1
end_operator
begin_operator
move k-p2 k-p5 k-p1 k-p5 s4 d-m1 d-p0
1
0 4
2
0 175 -1 0
0 176 0 1
1
end_operator
begin_operator
move k-p2 k-p5 k-p1 k-p6 s3 d-m1 d-p1
1
0 3
2
0 115 -1 0
0 176 0 1
1
end_operator
begin_operator
move k-p2 k-p5 k-p2 k-p4 s6 d-p0 d-m1
1
0 6
2
0 173 -1 0
0 176 0 1
1
end_operator
begin_operator
move k-p2 k-p5 k-p2 k-p6 s2 d-p0 d-p1
1
0 2
2
0 176 0 1
0 96 -1 0
1
end_operator
begin_operator
move k-p2 k-p5 k-p3 k-p4 s7 d-p1 d-m1
1
0 7
2
0 176 0 1
0 170 -1 0
1
end_operator
begin_operator
move k-p2 k-p5 k-p3 k-p5 s0 d-p1 d-p0
1
0 0
2
0 176 0 1
0 117 -1 0
1
end_operator
begin_operator
move k-p2 k-p5 k-p3 k-p6 s1 d-p1 d-p1
1
0 1
2
0 176 0 1
0 79 -1 0
1
end_operator
begin_operator
move k-p2 k-p6 k-p1 k-p5 s5 d-m1 d-m1
1
0 5
2
0 175 -1 0
0 96 0 1
1
end_operator
begin_operator
move k-p2 k-p6 k-p1 k-p6 s4 d-m1 d-p0
1
0 4
2
0 115 -1 0
0 96 0 1
1
end_operator
begin_operator
move k-p2 k-p6 k-p1 k-p7 s3 d-m1 d-p1
1
0 3
2
0 77 -1 0
0 96 0 1
1
end_operator
begin_operator
move k-p2 k-p6 k-p2 k-p5 s6 d-p0 d-m1
1
0 6
2
0 176 -1 0
0 96 0 1
1
end_operator
begin_operator
move k-p2 k-p6 k-p2 k-p7 s2 d-p0 d-p1
1
0 2
2
0 96 0 1
0 57 -1 0
1
end_operator
begin_operator
move k-p2 k-p6 k-p3 k-p5 s7 d-p1 d-m1
1
0 7
2
0 96 0 1
0 117 -1 0
1
end_operator
begin_operator
move k-p2 k-p6 k-p3 k-p6 s0 d-p1 d-p0
1
0 0
2
0 96 0 1
0 79 -1 0
1
end_operator
begin_operator
move k-p2 k-p6 k-p3 k-p7 s1 d-p1 d-p1
1
0 1
2
0 96 0 1
0 40 -1 0
1
end_operator
begin_operator
move k-p2 k-p7 k-p1 k-p6 s5 d-m1 d-m1
1
0 5
2
0 115 -1 0
0 57 0 1
1
end_operator
begin_operator
move k-p2 k-p7 k-p1 k-p7 s4 d-m1 d-p0
1
0 4
2
0 77 -1 0
0 57 0 1
1
end_operator
begin_operator
move k-p2 k-p7 k-p1 k-p8 s3 d-m1 d-p1
1
0 3
2
0 18 -1 0
0 57 0 1
1
end_operator
begin_operator
move k-p2 k-p7 k-p2 k-p6 s6 d-p0 d-m1
1
0 6
2
0 96 -1 0
0 57 0 1
1
end_operator
begin_operator
move k-p2 k-p7 k-p3 k-p6 s7 d-p1 d-m1
1
0 7
2
0 57 0 1
0 79 -1 0
1
end_operator
begin_operator
move k-p2 k-p7 k-p3 k-p7 s0 d-p1 d-p0
1
0 0
2
0 57 0 1
0 40 -1 0
1
end_operator
begin_operator
move k-p3 k-m3 k-p2 k-m2 s3 d-m1 d-p1
1
0 3
2
0 4 -1 0
0 143 0 1
1
end_operator
begin_operator
move k-p3 k-m3 k-p2 k-m4 s5 d-m1 d-m1
1
0 5
2
0 141 -1 0
0 143 0 1
1
end_operator
begin_operator
move k-p3 k-m3 k-p3 k-m4 s6 d-p0 d-m1
1
0 6
2
0 143 0 1
0 142 -1 0
1
end_operator
begin_operator
move k-p3 k-m3 k-p4 k-m2 s1 d-p1 d-p1
1
0 1
2
0 143 0 1
0 147 -1 0
1
end_operator
begin_operator
move k-p3 k-m3 k-p4 k-m3 s0 d-p1 d-p0
1
0 0
2
0 143 0 1
0 144 -1 0
1
end_operator
begin_operator
move k-p3 k-m3 k-p4 k-m4 s7 d-p1 d-m1
1
0 7
2
0 143 0 1
0 119 -1 0
1
end_operator
begin_operator
move k-p3 k-m4 k-p2 k-m4 s4 d-m1 d-p0
1
0 4
2
0 141 -1 0
0 142 0 1
1
end_operator
begin_operator
move k-p3 k-m4 k-p2 k-m5 s5 d-m1 d-m1
1
0 5
2
0 140 -1 0
0 142 0 1
1
end_operator
begin_operator
move k-p3 k-m4 k-p3 k-m3 s2 d-p0 d-p1
1
0 2
2
0 143 -1 0
0 142 0 1
1
end_operator
begin_operator
move k-p3 k-m4 k-p3 k-m5 s6 d-p0 d-m1
1
0 6
2
0 142 0 1
0 114 -1 0
1
end_operator
begin_operator
move k-p3 k-m4 k-p4 k-m3 s1 d-p1 d-p1
1
0 1
2
0 142 0 1
0 144 -1 0
1
end_operator
begin_operator
move k-p3 k-m4 k-p4 k-m4 s0 d-p1 d-p0
1
0 0
2
0 142 0 1
0 119 -1 0
1
end_operator
begin_operator
move k-p3 k-m4 k-p4 k-m5 s7 d-p1 d-m1
1
0 7
2
0 142 0 1
0 94 -1 0
1
end_operator
begin_operator
move k-p3 k-m5 k-p2 k-m4 s3 d-m1 d-p1
1
0 3
2
0 141 -1 0
0 114 0 1
1
end_operator
begin_operator
move k-p3 k-m5 k-p2 k-m5 s4 d-m1 d-p0
1
0 4
2
0 140 -1 0
0 114 0 1
1
end_operator
begin_operator
move k-p3 k-m5 k-p2 k-m6 s5 d-m1 d-m1
1
0 5
2
0 93 -1 0
0 114 0 1
1
end_operator
begin_operator
move k-p3 k-m5 k-p3 k-m4 s2 d-p0 d-p1
1
0 2
2
0 142 -1 0
0 114 0 1
1
end_operator
begin_operator
move k-p3 k-m5 k-p3 k-m6 s6 d-p0 d-m1
1
0 6
2
0 114 0 1
0 76 -1 0
1
end_operator
begin_operator
move k-p3 k-m5 k-p4 k-m4 s1 d-p1 d-p1
1
0 1
2
0 114 0 1
0 119 -1 0
1
end_operator
begin_operator
move k-p3 k-m5 k-p4 k-m5 s0 d-p1 d-p0
1
0 0
2
0 114 0 1
0 94 -1 0
1
end_operator
begin_operator
move k-p3 k-m5 k-p4 k-m6 s7 d-p1 d-m1
1
0 7
2
0 114 0 1
0 56 -1 0
1
end_operator
begin_operator
move k-p3 k-m6 k-p2 k-m5 s3 d-m1 d-p1
1
0 3
2
0 140 -1 0
0 76 0 1
1
end_operator
begin_operator
move k-p3 k-m6 k-p2 k-m6 s4 d-m1 d-p0
1
0 4
2
0 93 -1 0
0 76 0 1
1
end_operator
begin_operator
move k-p3 k-m6 k-p2 k-m7 s5 d-m1 d-m1
1
0 5
2
0 55 -1 0
0 76 0 1
1
end_operator
begin_operator
move k-p3 k-m6 k-p3 k-m5 s2 d-p0 d-p1
1
0 2
2
0 114 -1 0
0 76 0 1
1
end_operator
begin_operator
move k-p3 k-m6 k-p3 k-m7 s6 d-p0 d-m1
1
0 6
2
0 76 0 1
0 37 -1 0
1
end_operator
begin_operator
move k-p3 k-m6 k-p4 k-m5 s1 d-p1 d-p1
1
0 1
2
0 76 0 1
0 94 -1 0
1
end_operator
begin_operator
move k-p3 k-m6 k-p4 k-m6 s0 d-p1 d-p0
1
0 0
2
0 76 0 1
0 56 -1 0
1
end_operator
begin_operator
move k-p3 k-m6 k-p4 k-m7 s7 d-p1 d-m1
1
0 7
2
0 76 0 1
0 22 -1 0
1
end_operator
begin_operator
move k-p3 k-m7 k-p2 k-m6 s3 d-m1 d-p1
1
0 3
2
0 93 -1 0
0 37 0 1
1
end_operator
begin_operator
move k-p3 k-m7 k-p2 k-m7 s4 d-m1 d-p0
1
0 4
2
0 55 -1 0
0 37 0 1
1
end_operator
begin_operator
move k-p3 k-m7 k-p3 k-m6 s2 d-p0 d-p1
1
0 2
2
0 76 -1 0
0 37 0 1
1
end_operator
begin_operator
move k-p3 k-m7 k-p4 k-m6 s1 d-p1 d-p1
1
0 1
2
0 37 0 1
0 56 -1 0
1
end_operator
begin_operator
move k-p3 k-m7 k-p4 k-m7 s0 d-p1 d-p0
1
0 0
2
0 37 0 1
0 22 -1 0
1
end_operator
begin_operator
move k-p3 k-p0 k-p4 k-m1 s7 d-p1 d-m1
1
0 7
2
0 7 0 1
0 156 -1 0
1
end_operator
begin_operator
move k-p3 k-p0 k-p4 k-p0 s0 d-p1 d-p0
1
0 0
2
0 7 0 1
0 160 -1 0
1
end_operator
begin_operator
move k-p3 k-p0 k-p4 k-p1 s1 d-p1 d-p1
1
0 1
2
0 7 0 1
0 164 -1 0
1
end_operator
begin_operator
move k-p3 k-p3 k-p2 k-p2 s5 d-m1 d-m1
1
0 5
2
0 3 -1 0
0 169 0 1
1
end_operator
begin_operator
move k-p3 k-p3 k-p2 k-p4 s3 d-m1 d-p1
1
0 3
2
0 173 -1 0
0 169 0 1
1
end_operator
begin_operator
move k-p3 k-p3 k-p3 k-p4 s2 d-p0 d-p1
1
0 2
2
0 169 0 1
0 170 -1 0
1
end_operator
begin_operator
move k-p3 k-p3 k-p4 k-p2 s7 d-p1 d-m1
1
0 7
2
0 169 0 1
0 167 -1 0
1
end_operator
begin_operator
move k-p3 k-p3 k-p4 k-p3 s0 d-p1 d-p0
1
0 0
2
0 169 0 1
0 168 -1 0
1
end_operator
begin_operator
move k-p3 k-p3 k-p4 k-p4 s1 d-p1 d-p1
1
0 1
2
0 169 0 1
0 122 -1 0
1
end_operator
begin_operator
move k-p3 k-p4 k-p2 k-p4 s4 d-m1 d-p0
1
0 4
2
0 173 -1 0
0 170 0 1
1
end_operator
begin_operator
move k-p3 k-p4 k-p2 k-p5 s3 d-m1 d-p1
1
0 3
2
0 176 -1 0
0 170 0 1
1
end_operator
begin_operator
move k-p3 k-p4 k-p3 k-p3 s6 d-p0 d-m1
1
0 6
2
0 169 -1 0
0 170 0 1
1
end_operator
begin_operator
move k-p3 k-p4 k-p3 k-p5 s2 d-p0 d-p1
1
0 2
2
0 170 0 1
0 117 -1 0
1
end_operator
begin_operator
move k-p3 k-p4 k-p4 k-p3 s7 d-p1 d-m1
1
0 7
2
0 170 0 1
0 168 -1 0
1
end_operator
begin_operator
move k-p3 k-p4 k-p4 k-p4 s0 d-p1 d-p0
1
0 0
2
0 170 0 1
0 122 -1 0
1
end_operator
begin_operator
move k-p3 k-p4 k-p4 k-p5 s1 d-p1 d-p1
1
0 1
2
0 170 0 1
0 97 -1 0
1
end_operator
begin_operator
move k-p3 k-p5 k-p2 k-p4 s5 d-m1 d-m1
1
0 5
2
0 173 -1 0
0 117 0 1
1
end_operator
begin_operator
move k-p3 k-p5 k-p2 k-p5 s4 d-m1 d-p0
1
0 4
2
0 176 -1 0
0 117 0 1
1
end_operator
begin_operator
move k-p3 k-p5 k-p2 k-p6 s3 d-m1 d-p1
1
0 3
2
0 96 -1 0
0 117 0 1
1
end_operator
begin_operator
move k-p3 k-p5 k-p3 k-p4 s6 d-p0 d-m1
1
0 6
2
0 170 -1 0
0 117 0 1
1
end_operator
begin_operator
move k-p3 k-p5 k-p3 k-p6 s2 d-p0 d-p1
1
0 2
2
0 117 0 1
0 79 -1 0
1
end_operator
begin_operator
move k-p3 k-p5 k-p4 k-p4 s7 d-p1 d-m1
1
0 7
2
0 117 0 1
0 122 -1 0
1
end_operator
begin_operator
move k-p3 k-p5 k-p4 k-p5 s0 d-p1 d-p0
1
0 0
2
0 117 0 1
0 97 -1 0
1
end_operator
begin_operator
move k-p3 k-p5 k-p4 k-p6 s1 d-p1 d-p1
1
0 1
2
0 117 0 1
0 58 -1 0
1
end_operator
begin_operator
move k-p3 k-p6 k-p2 k-p5 s5 d-m1 d-m1
1
0 5
2
0 176 -1 0
0 79 0 1
1
end_operator
begin_operator
move k-p3 k-p6 k-p2 k-p6 s4 d-m1 d-p0
1
0 4
2
0 96 -1 0
0 79 0 1
1
end_operator
begin_operator
move k-p3 k-p6 k-p2 k-p7 s3 d-m1 d-p1
1
0 3
2
0 57 -1 0
0 79 0 1
1
end_operator
begin_operator
move k-p3 k-p6 k-p3 k-p5 s6 d-p0 d-m1
1
0 6
2
0 117 -1 0
0 79 0 1
1
end_operator
begin_operator
move k-p3 k-p6 k-p3 k-p7 s2 d-p0 d-p1
1
0 2
2
0 79 0 1
0 40 -1 0
1
end_operator
begin_operator
move k-p3 k-p6 k-p4 k-p5 s7 d-p1 d-m1
1
0 7
2
0 79 0 1
0 97 -1 0
1
end_operator
begin_operator
move k-p3 k-p6 k-p4 k-p6 s0 d-p1 d-p0
1
0 0
2
0 79 0 1
0 58 -1 0
1
end_operator
begin_operator
move k-p3 k-p6 k-p4 k-p7 s1 d-p1 d-p1
1
0 1
2
0 79 0 1
0 23 -1 0
1
end_operator
begin_operator
move k-p3 k-p7 k-p2 k-p6 s5 d-m1 d-m1
1
0 5
2
0 96 -1 0
0 40 0 1
1
end_operator
begin_operator
move k-p3 k-p7 k-p2 k-p7 s4 d-m1 d-p0
1
0 4
2
0 57 -1 0
0 40 0 1
1
end_operator
begin_operator
move k-p3 k-p7 k-p3 k-p6 s6 d-p0 d-m1
1
0 6
2
0 79 -1 0
0 40 0 1
1
end_operator
begin_operator
move k-p3 k-p7 k-p4 k-p6 s7 d-p1 d-m1
1
0 7
2
0 40 0 1
0 58 -1 0
1
end_operator
begin_operator
move k-p3 k-p7 k-p4 k-p7 s0 d-p1 d-p0
1
0 0
2
0 40 0 1
0 23 -1 0
1
end_operator
begin_operator
move k-p4 k-m1 k-p3 k-p0 s3 d-m1 d-p1
1
0 3
2
0 7 -1 0
0 156 0 1
1
end_operator
begin_operator
move k-p4 k-m1 k-p4 k-m2 s6 d-p0 d-m1
1
0 6
2
0 156 0 1
0 147 -1 0
1
end_operator
begin_operator
move k-p4 k-m1 k-p4 k-p0 s2 d-p0 d-p1
1
0 2
2
0 156 0 1
0 160 -1 0
1
end_operator
begin_operator
move k-p4 k-m1 k-p5 k-m1 s0 d-p1 d-p0
1
0 0
2
0 156 0 1
0 157 -1 0
1
end_operator
begin_operator
move k-p4 k-m1 k-p5 k-m2 s7 d-p1 d-m1
1
0 7
2
0 156 0 1
0 148 -1 0
1
end_operator
begin_operator
move k-p4 k-m1 k-p5 k-p0 s1 d-p1 d-p1
1
0 1
2
0 156 0 1
0 161 -1 0
1
end_operator
begin_operator
move k-p4 k-m2 k-p3 k-m3 s5 d-m1 d-m1
1
0 5
2
0 143 -1 0
0 147 0 1
1
end_operator
begin_operator
move k-p4 k-m2 k-p4 k-m1 s2 d-p0 d-p1
1
0 2
2
0 156 -1 0
0 147 0 1
1
end_operator
begin_operator
move k-p4 k-m2 k-p4 k-m3 s6 d-p0 d-m1
1
0 6
2
0 147 0 1
0 144 -1 0
1
end_operator
begin_operator
move k-p4 k-m2 k-p5 k-m1 s1 d-p1 d-p1
1
0 1
2
0 147 0 1
0 157 -1 0
1
end_operator
begin_operator
move k-p4 k-m2 k-p5 k-m2 s0 d-p1 d-p0
1
0 0
2
0 147 0 1
0 148 -1 0
1
end_operator
begin_operator
move k-p4 k-m2 k-p5 k-m3 s7 d-p1 d-m1
1
0 7
2
0 147 0 1
0 118 -1 0
1
end_operator
begin_operator
move k-p4 k-m3 k-p3 k-m3 s4 d-m1 d-p0
1
0 4
2
0 143 -1 0
0 144 0 1
1
end_operator
begin_operator
move k-p4 k-m3 k-p3 k-m4 s5 d-m1 d-m1
1
0 5
2
0 142 -1 0
0 144 0 1
1
end_operator
begin_operator
move k-p4 k-m3 k-p4 k-m2 s2 d-p0 d-p1
1
0 2
2
0 147 -1 0
0 144 0 1
1
end_operator
begin_operator
move k-p4 k-m3 k-p4 k-m4 s6 d-p0 d-m1
1
0 6
2
0 144 0 1
0 119 -1 0
1
end_operator
begin_operator
move k-p4 k-m3 k-p5 k-m2 s1 d-p1 d-p1
1
0 1
2
0 144 0 1
0 148 -1 0
1
end_operator
begin_operator
move k-p4 k-m3 k-p5 k-m3 s0 d-p1 d-p0
1
0 0
2
0 144 0 1
0 118 -1 0
1
end_operator
begin_operator
move k-p4 k-m3 k-p5 k-m4 s7 d-p1 d-m1
1
0 7
2
0 144 0 1
0 95 -1 0
1
end_operator
begin_operator
move k-p4 k-m4 k-p3 k-m3 s3 d-m1 d-p1
1
0 3
2
0 143 -1 0
0 119 0 1
1
end_operator
begin_operator
move k-p4 k-m4 k-p3 k-m4 s4 d-m1 d-p0
1
0 4
2
0 142 -1 0
0 119 0 1
1
end_operator
begin_operator
move k-p4 k-m4 k-p3 k-m5 s5 d-m1 d-m1
1
0 5
2
0 114 -1 0
0 119 0 1
1
end_operator
begin_operator
move k-p4 k-m4 k-p4 k-m3 s2 d-p0 d-p1
1
0 2
2
0 144 -1 0
0 119 0 1
1
end_operator
begin_operator
move k-p4 k-m4 k-p4 k-m5 s6 d-p0 d-m1
1
0 6
2
0 119 0 1
0 94 -1 0
1
end_operator
begin_operator
move k-p4 k-m4 k-p5 k-m3 s1 d-p1 d-p1
1
0 1
2
0 119 0 1
0 118 -1 0
1
end_operator
begin_operator
move k-p4 k-m4 k-p5 k-m4 s0 d-p1 d-p0
1
0 0
2
0 119 0 1
0 95 -1 0
1
end_operator
begin_operator
move k-p4 k-m4 k-p5 k-m5 s7 d-p1 d-m1
1
0 7
2
0 119 0 1
0 60 -1 0
1
end_operator
begin_operator
move k-p4 k-m5 k-p3 k-m4 s3 d-m1 d-p1
1
0 3
2
0 142 -1 0
0 94 0 1
1
end_operator
begin_operator
move k-p4 k-m5 k-p3 k-m5 s4 d-m1 d-p0
1
0 4
2
0 114 -1 0
0 94 0 1
1
end_operator
begin_operator
move k-p4 k-m5 k-p3 k-m6 s5 d-m1 d-m1
1
0 5
2
0 76 -1 0
0 94 0 1
1
end_operator
begin_operator
move k-p4 k-m5 k-p4 k-m4 s2 d-p0 d-p1
1
0 2
2
0 119 -1 0
0 94 0 1
1
end_operator
begin_operator
move k-p4 k-m5 k-p4 k-m6 s6 d-p0 d-m1
1
0 6
2
0 94 0 1
0 56 -1 0
1
end_operator
begin_operator
move k-p4 k-m5 k-p5 k-m4 s1 d-p1 d-p1
1
0 1
2
0 94 0 1
0 95 -1 0
1
end_operator
begin_operator
move k-p4 k-m5 k-p5 k-m5 s0 d-p1 d-p0
1
0 0
2
0 94 0 1
0 60 -1 0
1
end_operator
begin_operator
move k-p4 k-m5 k-p5 k-m6 s7 d-p1 d-m1
1
0 7
2
0 94 0 1
0 38 -1 0
1
end_operator
begin_operator
move k-p4 k-m6 k-p3 k-m5 s3 d-m1 d-p1
1
0 3
2
0 114 -1 0
0 56 0 1
1
end_operator
begin_operator
move k-p4 k-m6 k-p3 k-m6 s4 d-m1 d-p0
1
0 4
2
0 76 -1 0
0 56 0 1
1
end_operator
begin_operator
move k-p4 k-m6 k-p3 k-m7 s5 d-m1 d-m1
1
0 5
2
0 37 -1 0
0 56 0 1
1
end_operator
begin_operator
move k-p4 k-m6 k-p4 k-m5 s2 d-p0 d-p1
1
0 2
2
0 94 -1 0
0 56 0 1
1
end_operator
begin_operator
move k-p4 k-m6 k-p4 k-m7 s6 d-p0 d-m1
1
0 6
2
0 56 0 1
0 22 -1 0
1
end_operator
begin_operator
move k-p4 k-m6 k-p5 k-m5 s1 d-p1 d-p1
1
0 1
2
0 56 0 1
0 60 -1 0
1
end_operator
begin_operator
move k-p4 k-m6 k-p5 k-m6 s0 d-p1 d-p0
1
0 0
2
0 56 0 1
0 38 -1 0
1
end_operator
begin_operator
move k-p4 k-m7 k-p3 k-m6 s3 d-m1 d-p1
1
0 3
2
0 76 -1 0
0 22 0 1
1
end_operator
begin_operator
move k-p4 k-m7 k-p3 k-m7 s4 d-m1 d-p0
1
0 4
2
0 37 -1 0
0 22 0 1
1
end_operator
begin_operator
move k-p4 k-m7 k-p4 k-m6 s2 d-p0 d-p1
1
0 2
2
0 56 -1 0
0 22 0 1
1
end_operator
begin_operator
move k-p4 k-m7 k-p5 k-m6 s1 d-p1 d-p1
1
0 1
2
0 22 0 1
0 38 -1 0
1
end_operator
begin_operator
move k-p4 k-p0 k-p3 k-p0 s4 d-m1 d-p0
1
0 4
2
0 7 -1 0
0 160 0 1
1
end_operator
begin_operator
move k-p4 k-p0 k-p4 k-m1 s6 d-p0 d-m1
1
0 6
2
0 156 -1 0
0 160 0 1
1
end_operator
begin_operator
move k-p4 k-p0 k-p4 k-p1 s2 d-p0 d-p1
1
0 2
2
0 160 0 1
0 164 -1 0
1
end_operator
begin_operator
move k-p4 k-p0 k-p5 k-m1 s7 d-p1 d-m1
1
0 7
2
0 160 0 1
0 157 -1 0
1
end_operator
begin_operator
move k-p4 k-p0 k-p5 k-p0 s0 d-p1 d-p0
1
0 0
2
0 160 0 1
0 161 -1 0
1
end_operator
begin_operator
move k-p4 k-p0 k-p5 k-p1 s1 d-p1 d-p1
1
0 1
2
0 160 0 1
0 165 -1 0
1
end_operator
begin_operator
move k-p4 k-p1 k-p3 k-p0 s5 d-m1 d-m1
1
0 5
2
0 7 -1 0
0 164 0 1
1
end_operator
begin_operator
move k-p4 k-p1 k-p4 k-p0 s6 d-p0 d-m1
1
0 6
2
0 160 -1 0
0 164 0 1
1
end_operator
begin_operator
move k-p4 k-p1 k-p4 k-p2 s2 d-p0 d-p1
1
0 2
2
0 164 0 1
0 167 -1 0
1
end_operator
begin_operator
move k-p4 k-p1 k-p5 k-p0 s7 d-p1 d-m1
1
0 7
2
0 164 0 1
0 161 -1 0
1
end_operator
begin_operator
move k-p4 k-p1 k-p5 k-p1 s0 d-p1 d-p0
1
0 0
2
0 164 0 1
0 165 -1 0
1
end_operator
begin_operator
move k-p4 k-p1 k-p5 k-p2 s1 d-p1 d-p1
1
0 1
2
0 164 0 1
0 166 -1 0
1
end_operator
begin_operator
move k-p4 k-p2 k-p3 k-p3 s3 d-m1 d-p1
1
0 3
2
0 169 -1 0
0 167 0 1
1
end_operator
begin_operator
move k-p4 k-p2 k-p4 k-p1 s6 d-p0 d-m1
1
0 6
2
0 164 -1 0
0 167 0 1
1
end_operator
begin_operator
move k-p4 k-p2 k-p4 k-p3 s2 d-p0 d-p1
1
0 2
2
0 167 0 1
0 168 -1 0
1
end_operator
begin_operator
move k-p4 k-p2 k-p5 k-p1 s7 d-p1 d-m1
1
0 7
2
0 167 0 1
0 165 -1 0
1
end_operator
begin_operator
move k-p4 k-p2 k-p5 k-p2 s0 d-p1 d-p0
1
0 0
2
0 167 0 1
0 166 -1 0
1
end_operator
begin_operator
move k-p4 k-p2 k-p5 k-p3 s1 d-p1 d-p1
1
0 1
2
0 167 0 1
0 121 -1 0
1
end_operator
begin_operator
move k-p4 k-p3 k-p3 k-p3 s4 d-m1 d-p0
1
0 4
2
0 169 -1 0
0 168 0 1
1
end_operator
begin_operator
move k-p4 k-p3 k-p3 k-p4 s3 d-m1 d-p1
1
0 3
2
0 170 -1 0
0 168 0 1
1
end_operator
begin_operator
move k-p4 k-p3 k-p4 k-p2 s6 d-p0 d-m1
1
0 6
2
0 167 -1 0
0 168 0 1
1
end_operator
begin_operator
move k-p4 k-p3 k-p4 k-p4 s2 d-p0 d-p1
1
0 2
2
0 168 0 1
0 122 -1 0
1
end_operator
begin_operator
move k-p4 k-p3 k-p5 k-p2 s7 d-p1 d-m1
1
0 7
2
0 168 0 1
0 166 -1 0
1
end_operator
begin_operator
move k-p4 k-p3 k-p5 k-p3 s0 d-p1 d-p0
1
0 0
2
0 168 0 1
0 121 -1 0
1
end_operator
begin_operator
move k-p4 k-p3 k-p5 k-p4 s1 d-p1 d-p1
1
0 1
2
0 168 0 1
0 98 -1 0
1
end_operator
begin_operator
move k-p4 k-p4 k-p3 k-p3 s5 d-m1 d-m1
1
0 5
2
0 169 -1 0
0 122 0 1
1
end_operator
begin_operator
move k-p4 k-p4 k-p3 k-p4 s4 d-m1 d-p0
1
0 4
2
0 170 -1 0
0 122 0 1
1
end_operator
begin_operator
move k-p4 k-p4 k-p3 k-p5 s3 d-m1 d-p1
1
0 3
2
0 117 -1 0
0 122 0 1
1
end_operator
begin_operator
move k-p4 k-p4 k-p4 k-p3 s6 d-p0 d-m1
1
0 6
2
0 168 -1 0
0 122 0 1
1
end_operator
begin_operator
move k-p4 k-p4 k-p4 k-p5 s2 d-p0 d-p1
1
0 2
2
0 122 0 1
0 97 -1 0
1
end_operator
begin_operator
move k-p4 k-p4 k-p5 k-p3 s7 d-p1 d-m1
1
0 7
2
0 122 0 1
0 121 -1 0
1
end_operator
begin_operator
move k-p4 k-p4 k-p5 k-p4 s0 d-p1 d-p0
1
0 0
2
0 122 0 1
0 98 -1 0
1
end_operator
begin_operator
move k-p4 k-p4 k-p5 k-p5 s1 d-p1 d-p1
1
0 1
2
0 122 0 1
0 63 -1 0
1
end_operator
begin_operator
move k-p4 k-p5 k-p3 k-p4 s5 d-m1 d-m1
1
0 5
2
0 170 -1 0
0 97 0 1
1
end_operator
begin_operator
move k-p4 k-p5 k-p3 k-p5 s4 d-m1 d-p0
1
0 4
2
0 117 -1 0
0 97 0 1
1
end_operator
begin_operator
move k-p4 k-p5 k-p3 k-p6 s3 d-m1 d-p1
1
0 3
2
0 79 -1 0
0 97 0 1
1
end_operator
begin_operator
move k-p4 k-p5 k-p4 k-p4 s6 d-p0 d-m1
1
0 6
2
0 122 -1 0
0 97 0 1
1
end_operator
begin_operator
move k-p4 k-p5 k-p4 k-p6 s2 d-p0 d-p1
1
0 2
2
0 97 0 1
0 58 -1 0
1
end_operator
begin_operator
move k-p4 k-p5 k-p5 k-p4 s7 d-p1 d-m1
1
0 7
2
0 97 0 1
0 98 -1 0
1
end_operator
begin_operator
move k-p4 k-p5 k-p5 k-p5 s0 d-p1 d-p0
1
0 0
2
0 97 0 1
0 63 -1 0
1
end_operator
begin_operator
move k-p4 k-p5 k-p5 k-p6 s1 d-p1 d-p1
1
0 1
2
0 97 0 1
0 41 -1 0
1
end_operator
begin_operator
move k-p4 k-p6 k-p3 k-p5 s5 d-m1 d-m1
1
0 5
2
0 117 -1 0
0 58 0 1
1
end_operator
begin_operator
move k-p4 k-p6 k-p3 k-p6 s4 d-m1 d-p0
1
0 4
2
0 79 -1 0
0 58 0 1
1
end_operator
begin_operator
move k-p4 k-p6 k-p3 k-p7 s3 d-m1 d-p1
1
0 3
2
0 40 -1 0
0 58 0 1
1
end_operator
begin_operator
move k-p4 k-p6 k-p4 k-p5 s6 d-p0 d-m1
1
0 6
2
0 97 -1 0
0 58 0 1
1
end_operator
begin_operator
move k-p4 k-p6 k-p4 k-p7 s2 d-p0 d-p1
1
0 2
2
0 58 0 1
0 23 -1 0
1
end_operator
begin_operator
move k-p4 k-p6 k-p5 k-p5 s7 d-p1 d-m1
1
0 7
2
0 58 0 1
0 63 -1 0
1
end_operator
begin_operator
move k-p4 k-p6 k-p5 k-p6 s0 d-p1 d-p0
1
0 0
2
0 58 0 1
0 41 -1 0
1
end_operator
begin_operator
move k-p4 k-p7 k-p3 k-p6 s5 d-m1 d-m1
1
0 5
2
0 79 -1 0
0 23 0 1
1
end_operator
begin_operator
move k-p4 k-p7 k-p3 k-p7 s4 d-m1 d-p0
1
0 4
2
0 40 -1 0
0 23 0 1
1
end_operator
begin_operator
move k-p4 k-p7 k-p4 k-p6 s6 d-p0 d-m1
1
0 6
2
0 58 -1 0
0 23 0 1
1
end_operator
begin_operator
move k-p4 k-p7 k-p5 k-p6 s7 d-p1 d-m1
1
0 7
2
0 23 0 1
0 41 -1 0
1
end_operator
begin_operator
move k-p5 k-m1 k-p4 k-m1 s4 d-m1 d-p0
1
0 4
2
0 156 -1 0
0 157 0 1
1
end_operator
begin_operator
move k-p5 k-m1 k-p4 k-m2 s5 d-m1 d-m1
1
0 5
2
0 147 -1 0
0 157 0 1
1
end_operator
begin_operator
move k-p5 k-m1 k-p4 k-p0 s3 d-m1 d-p1
1
0 3
2
0 160 -1 0
0 157 0 1
1
end_operator
begin_operator
move k-p5 k-m1 k-p5 k-m2 s6 d-p0 d-m1
1
0 6
2
0 157 0 1
0 148 -1 0
1
end_operator
begin_operator
move k-p5 k-m1 k-p5 k-p0 s2 d-p0 d-p1
1
0 2
2
0 157 0 1
0 161 -1 0
1
end_operator
begin_operator
move k-p5 k-m1 k-p6 k-m1 s0 d-p1 d-p0
1
0 0
2
0 157 0 1
0 120 -1 0
1
end_operator
begin_operator
move k-p5 k-m1 k-p6 k-m2 s7 d-p1 d-m1
1
0 7
2
0 157 0 1
0 99 -1 0
1
end_operator
begin_operator
move k-p5 k-m1 k-p6 k-p0 s1 d-p1 d-p1
1
0 1
2
0 157 0 1
0 124 -1 0
1
end_operator
begin_operator
move k-p5 k-m2 k-p4 k-m1 s3 d-m1 d-p1
1
0 3
2
0 156 -1 0
0 148 0 1
1
end_operator
begin_operator
move k-p5 k-m2 k-p4 k-m2 s4 d-m1 d-p0
1
0 4
2
0 147 -1 0
0 148 0 1
1
end_operator
begin_operator
move k-p5 k-m2 k-p4 k-m3 s5 d-m1 d-m1
1
0 5
2
0 144 -1 0
0 148 0 1
1
end_operator
begin_operator
move k-p5 k-m2 k-p5 k-m1 s2 d-p0 d-p1
1
0 2
2
0 157 -1 0
0 148 0 1
1
end_operator
begin_operator
move k-p5 k-m2 k-p5 k-m3 s6 d-p0 d-m1
1
0 6
2
0 148 0 1
0 118 -1 0
1
end_operator
begin_operator
move k-p5 k-m2 k-p6 k-m1 s1 d-p1 d-p1
1
0 1
2
0 148 0 1
0 120 -1 0
1
end_operator
begin_operator
move k-p5 k-m2 k-p6 k-m2 s0 d-p1 d-p0
1
0 0
2
0 148 0 1
0 99 -1 0
1
end_operator
begin_operator
move k-p5 k-m2 k-p6 k-m3 s7 d-p1 d-m1
1
0 7
2
0 148 0 1
0 80 -1 0
1
end_operator
begin_operator
move k-p5 k-m3 k-p4 k-m2 s3 d-m1 d-p1
1
0 3
2
0 147 -1 0
0 118 0 1
1
end_operator
begin_operator
move k-p5 k-m3 k-p4 k-m3 s4 d-m1 d-p0
1
0 4
2
0 144 -1 0
0 118 0 1
1
end_operator
begin_operator
move k-p5 k-m3 k-p4 k-m4 s5 d-m1 d-m1
1
0 5
2
0 119 -1 0
0 118 0 1
1
end_operator
begin_operator
move k-p5 k-m3 k-p5 k-m2 s2 d-p0 d-p1
1
0 2
2
0 148 -1 0
0 118 0 1
1
end_operator
begin_operator
move k-p5 k-m3 k-p5 k-m4 s6 d-p0 d-m1
1
0 6
2
0 118 0 1
0 95 -1 0
1
end_operator
begin_operator
move k-p5 k-m3 k-p6 k-m2 s1 d-p1 d-p1
1
0 1
2
0 118 0 1
0 99 -1 0
1
end_operator
begin_operator
move k-p5 k-m3 k-p6 k-m3 s0 d-p1 d-p0
1
0 0
2
0 118 0 1
0 80 -1 0
1
end_operator
begin_operator
move k-p5 k-m3 k-p6 k-m4 s7 d-p1 d-m1
1
0 7
2
0 118 0 1
0 59 -1 0
1
end_operator
begin_operator
move k-p5 k-m4 k-p4 k-m3 s3 d-m1 d-p1
1
0 3
2
0 144 -1 0
0 95 0 1
1
end_operator
begin_operator
move k-p5 k-m4 k-p4 k-m4 s4 d-m1 d-p0
1
0 4
2
0 119 -1 0
0 95 0 1
1
end_operator
begin_operator
move k-p5 k-m4 k-p4 k-m5 s5 d-m1 d-m1
1
0 5
2
0 94 -1 0
0 95 0 1
1
end_operator
begin_operator
move k-p5 k-m4 k-p5 k-m3 s2 d-p0 d-p1
1
0 2
2
0 118 -1 0
0 95 0 1
1
end_operator
begin_operator
move k-p5 k-m4 k-p5 k-m5 s6 d-p0 d-m1
1
0 6
2
0 95 0 1
0 60 -1 0
1
end_operator
begin_operator
move k-p5 k-m4 k-p6 k-m3 s1 d-p1 d-p1
1
0 1
2
0 95 0 1
0 80 -1 0
1
end_operator
begin_operator
move k-p5 k-m4 k-p6 k-m4 s0 d-p1 d-p0
1
0 0
2
0 95 0 1
0 59 -1 0
1
end_operator
begin_operator
move k-p5 k-m4 k-p6 k-m5 s7 d-p1 d-m1
1
0 7
2
0 95 0 1
0 39 -1 0
1
end_operator
begin_operator
move k-p5 k-m5 k-p4 k-m4 s3 d-m1 d-p1
1
0 3
2
0 119 -1 0
0 60 0 1
1
end_operator
begin_operator
move k-p5 k-m5 k-p4 k-m5 s4 d-m1 d-p0
1
0 4
2
0 94 -1 0
0 60 0 1
1
end_operator
begin_operator
move k-p5 k-m5 k-p4 k-m6 s5 d-m1 d-m1
1
0 5
2
0 56 -1 0
0 60 0 1
1
end_operator
begin_operator
move k-p5 k-m5 k-p5 k-m4 s2 d-p0 d-p1
1
0 2
2
0 95 -1 0
0 60 0 1
1
end_operator
begin_operator
move k-p5 k-m5 k-p5 k-m6 s6 d-p0 d-m1
1
0 6
2
0 60 0 1
0 38 -1 0
1
end_operator
begin_operator
move k-p5 k-m5 k-p6 k-m4 s1 d-p1 d-p1
1
0 1
2
0 60 0 1
0 59 -1 0
1
end_operator
begin_operator
move k-p5 k-m5 k-p6 k-m5 s0 d-p1 d-p0
1
0 0
2
0 60 0 1
0 39 -1 0
1
end_operator
begin_operator
move k-p5 k-m6 k-p4 k-m5 s3 d-m1 d-p1
1
0 3
2
0 94 -1 0
0 38 0 1
1
end_operator
begin_operator
move k-p5 k-m6 k-p4 k-m6 s4 d-m1 d-p0
1
0 4
2
0 56 -1 0
0 38 0 1
1
end_operator
begin_operator
move k-p5 k-m6 k-p4 k-m7 s5 d-m1 d-m1
1
0 5
2
0 22 -1 0
0 38 0 1
1
end_operator
begin_operator
move k-p5 k-m6 k-p5 k-m5 s2 d-p0 d-p1
1
0 2
2
0 60 -1 0
0 38 0 1
1
end_operator
begin_operator
move k-p5 k-m6 k-p6 k-m5 s1 d-p1 d-p1
1
0 1
2
0 38 0 1
0 39 -1 0
1
end_operator
begin_operator
move k-p5 k-p0 k-p4 k-m1 s5 d-m1 d-m1
1
0 5
2
0 156 -1 0
0 161 0 1
1
end_operator
begin_operator
move k-p5 k-p0 k-p4 k-p0 s4 d-m1 d-p0
1
0 4
2
0 160 -1 0
0 161 0 1
1
end_operator
begin_operator
move k-p5 k-p0 k-p4 k-p1 s3 d-m1 d-p1
1
0 3
2
0 164 -1 0
0 161 0 1
1
end_operator
begin_operator
move k-p5 k-p0 k-p5 k-m1 s6 d-p0 d-m1
1
0 6
2
0 157 -1 0
0 161 0 1
1
end_operator
begin_operator
move k-p5 k-p0 k-p5 k-p1 s2 d-p0 d-p1
1
0 2
2
0 161 0 1
0 165 -1 0
1
end_operator
begin_operator
move k-p5 k-p0 k-p6 k-m1 s7 d-p1 d-m1
1
0 7
2
0 161 0 1
0 120 -1 0
1
end_operator
begin_operator
move k-p5 k-p0 k-p6 k-p0 s0 d-p1 d-p0
1
0 0
2
0 161 0 1
0 124 -1 0
1
end_operator
begin_operator
move k-p5 k-p0 k-p6 k-p1 s1 d-p1 d-p1
1
0 1
2
0 161 0 1
0 123 -1 0
1
end_operator
begin_operator
move k-p5 k-p1 k-p4 k-p0 s5 d-m1 d-m1
1
0 5
2
0 160 -1 0
0 165 0 1
1
end_operator
begin_operator
move k-p5 k-p1 k-p4 k-p1 s4 d-m1 d-p0
1
0 4
2
0 164 -1 0
0 165 0 1
1
end_operator
begin_operator
move k-p5 k-p1 k-p4 k-p2 s3 d-m1 d-p1
1
0 3
2
0 167 -1 0
0 165 0 1
1
end_operator
begin_operator
move k-p5 k-p1 k-p5 k-p0 s6 d-p0 d-m1
1
0 6
2
0 161 -1 0
0 165 0 1
1
end_operator
begin_operator
move k-p5 k-p1 k-p5 k-p2 s2 d-p0 d-p1
1
0 2
2
0 165 0 1
0 166 -1 0
1
end_operator
begin_operator
move k-p5 k-p1 k-p6 k-p0 s7 d-p1 d-m1
1
0 7
2
0 165 0 1
0 124 -1 0
1
end_operator
begin_operator
move k-p5 k-p1 k-p6 k-p1 s0 d-p1 d-p0
1
0 0
2
0 165 0 1
0 123 -1 0
1
end_operator
begin_operator
move k-p5 k-p1 k-p6 k-p2 s1 d-p1 d-p1
1
0 1
2
0 165 0 1
0 100 -1 0
1
end_operator
begin_operator
move k-p5 k-p2 k-p4 k-p1 s5 d-m1 d-m1
1
0 5
2
0 164 -1 0
0 166 0 1
1
end_operator
begin_operator
move k-p5 k-p2 k-p4 k-p2 s4 d-m1 d-p0
1
0 4
2
0 167 -1 0
0 166 0 1
1
end_operator
begin_operator
move k-p5 k-p2 k-p4 k-p3 s3 d-m1 d-p1
1
0 3
2
0 168 -1 0
0 166 0 1
1
end_operator
begin_operator
move k-p5 k-p2 k-p5 k-p1 s6 d-p0 d-m1
1
0 6
2
0 165 -1 0
0 166 0 1
1
end_operator
begin_operator
move k-p5 k-p2 k-p5 k-p3 s2 d-p0 d-p1
1
0 2
2
0 166 0 1
0 121 -1 0
1
end_operator
begin_operator
move k-p5 k-p2 k-p6 k-p1 s7 d-p1 d-m1
1
0 7
2
0 166 0 1
0 123 -1 0
1
end_operator
begin_operator
move k-p5 k-p2 k-p6 k-p2 s0 d-p1 d-p0
1
0 0
2
0 166 0 1
0 100 -1 0
1
end_operator
begin_operator
move k-p5 k-p2 k-p6 k-p3 s1 d-p1 d-p1
1
0 1
2
0 166 0 1
0 82 -1 0
1
end_operator
begin_operator
move k-p5 k-p3 k-p4 k-p2 s5 d-m1 d-m1
1
0 5
2
0 167 -1 0
0 121 0 1
1
end_operator
begin_operator
move k-p5 k-p3 k-p4 k-p3 s4 d-m1 d-p0
1
0 4
2
0 168 -1 0
0 121 0 1
1
end_operator
begin_operator
move k-p5 k-p3 k-p4 k-p4 s3 d-m1 d-p1
1
0 3
2
0 122 -1 0
0 121 0 1
1
end_operator
begin_operator
move k-p5 k-p3 k-p5 k-p2 s6 d-p0 d-m1
1
0 6
2
0 166 -1 0
0 121 0 1
1
end_operator
begin_operator
move k-p5 k-p3 k-p5 k-p4 s2 d-p0 d-p1
1
0 2
2
0 121 0 1
0 98 -1 0
1
end_operator
begin_operator
move k-p5 k-p3 k-p6 k-p2 s7 d-p1 d-m1
1
0 7
2
0 121 0 1
0 100 -1 0
1
end_operator
begin_operator
move k-p5 k-p3 k-p6 k-p3 s0 d-p1 d-p0
1
0 0
2
0 121 0 1
0 82 -1 0
1
end_operator
begin_operator
move k-p5 k-p3 k-p6 k-p4 s1 d-p1 d-p1
1
0 1
2
0 121 0 1
0 62 -1 0
1
end_operator
begin_operator
move k-p5 k-p4 k-p4 k-p3 s5 d-m1 d-m1
1
0 5
2
0 168 -1 0
0 98 0 1
1
end_operator
begin_operator
move k-p5 k-p4 k-p4 k-p4 s4 d-m1 d-p0
1
0 4
2
0 122 -1 0
0 98 0 1
1
end_operator
begin_operator
move k-p5 k-p4 k-p4 k-p5 s3 d-m1 d-p1
1
0 3
2
0 97 -1 0
0 98 0 1
1
end_operator
begin_operator
move k-p5 k-p4 k-p5 k-p3 s6 d-p0 d-m1
1
0 6
2
0 121 -1 0
0 98 0 1
1
end_operator
begin_operator
move k-p5 k-p4 k-p5 k-p5 s2 d-p0 d-p1
1
0 2
2
0 98 0 1
0 63 -1 0
1
end_operator
begin_operator
move k-p5 k-p4 k-p6 k-p3 s7 d-p1 d-m1
1
0 7
2
0 98 0 1
0 82 -1 0
1
end_operator
begin_operator
move k-p5 k-p4 k-p6 k-p4 s0 d-p1 d-p0
1
0 0
2
0 98 0 1
0 62 -1 0
1
end_operator
begin_operator
move k-p5 k-p4 k-p6 k-p5 s1 d-p1 d-p1
1
0 1
2
0 98 0 1
0 42 -1 0
1
end_operator
begin_operator
move k-p5 k-p5 k-p4 k-p4 s5 d-m1 d-m1
1
0 5
2
0 122 -1 0
0 63 0 1
1
end_operator
begin_operator
move k-p5 k-p5 k-p4 k-p5 s4 d-m1 d-p0
1
0 4
2
0 97 -1 0
0 63 0 1
1
end_operator
begin_operator
move k-p5 k-p5 k-p4 k-p6 s3 d-m1 d-p1
1
0 3
2
0 58 -1 0
0 63 0 1
1
end_operator
begin_operator
move k-p5 k-p5 k-p5 k-p4 s6 d-p0 d-m1
1
0 6
2
0 98 -1 0
0 63 0 1
1
end_operator
begin_operator
move k-p5 k-p5 k-p5 k-p6 s2 d-p0 d-p1
1
0 2
2
0 63 0 1
0 41 -1 0
1
end_operator
begin_operator
move k-p5 k-p5 k-p6 k-p4 s7 d-p1 d-m1
1
0 7
2
0 63 0 1
0 62 -1 0
1
end_operator
begin_operator
move k-p5 k-p5 k-p6 k-p5 s0 d-p1 d-p0
1
0 0
2
0 63 0 1
0 42 -1 0
1
end_operator
begin_operator
move k-p5 k-p6 k-p4 k-p5 s5 d-m1 d-m1
1
0 5
2
0 97 -1 0
0 41 0 1
1
end_operator
begin_operator
move k-p5 k-p6 k-p4 k-p6 s4 d-m1 d-p0
1
0 4
2
0 58 -1 0
0 41 0 1
1
end_operator
begin_operator
move k-p5 k-p6 k-p4 k-p7 s3 d-m1 d-p1
1
0 3
2
0 23 -1 0
0 41 0 1
1
end_operator
begin_operator
move k-p5 k-p6 k-p5 k-p5 s6 d-p0 d-m1
1
0 6
2
0 63 -1 0
0 41 0 1
1
end_operator
begin_operator
move k-p5 k-p6 k-p6 k-p5 s7 d-p1 d-m1
1
0 7
2
0 41 0 1
0 42 -1 0
1
end_operator
begin_operator
move k-p6 k-m1 k-p5 k-m1 s4 d-m1 d-p0
1
0 4
2
0 157 -1 0
0 120 0 1
1
end_operator
begin_operator
move k-p6 k-m1 k-p5 k-m2 s5 d-m1 d-m1
1
0 5
2
0 148 -1 0
0 120 0 1
1
end_operator
begin_operator
move k-p6 k-m1 k-p5 k-p0 s3 d-m1 d-p1
1
0 3
2
0 161 -1 0
0 120 0 1
1
end_operator
begin_operator
move k-p6 k-m1 k-p6 k-m2 s6 d-p0 d-m1
1
0 6
2
0 120 0 1
0 99 -1 0
1
end_operator
begin_operator
move k-p6 k-m1 k-p6 k-p0 s2 d-p0 d-p1
1
0 2
2
0 120 0 1
0 124 -1 0
1
end_operator
begin_operator
move k-p6 k-m1 k-p7 k-m1 s0 d-p1 d-p0
1
0 0
2
0 120 0 1
0 81 -1 0
1
end_operator
begin_operator
move k-p6 k-m1 k-p7 k-m2 s7 d-p1 d-m1
1
0 7
2
0 120 0 1
0 61 -1 0
1
end_operator
begin_operator
move k-p6 k-m1 k-p7 k-p0 s1 d-p1 d-p1
1
0 1
2
0 120 0 1
0 84 -1 0
1
end_operator
begin_operator
move k-p6 k-m2 k-p5 k-m1 s3 d-m1 d-p1
1
0 3
2
0 157 -1 0
0 99 0 1
1
end_operator
begin_operator
move k-p6 k-m2 k-p5 k-m2 s4 d-m1 d-p0
1
0 4
2
0 148 -1 0
0 99 0 1
1
end_operator
begin_operator
move k-p6 k-m2 k-p5 k-m3 s5 d-m1 d-m1
1
0 5
2
0 118 -1 0
0 99 0 1
1
end_operator
begin_operator
move k-p6 k-m2 k-p6 k-m1 s2 d-p0 d-p1
1
0 2
2
0 120 -1 0
0 99 0 1
1
end_operator
begin_operator
move k-p6 k-m2 k-p6 k-m3 s6 d-p0 d-m1
1
0 6
2
0 99 0 1
0 80 -1 0
1
end_operator
begin_operator
move k-p6 k-m2 k-p7 k-m1 s1 d-p1 d-p1
1
0 1
2
0 99 0 1
0 81 -1 0
1
end_operator
begin_operator
move k-p6 k-m2 k-p7 k-m2 s0 d-p1 d-p0
1
0 0
2
0 99 0 1
0 61 -1 0
1
end_operator
begin_operator
move k-p6 k-m2 k-p7 k-m3 s7 d-p1 d-m1
1
0 7
2
0 99 0 1
0 43 -1 0
1
end_operator
begin_operator
move k-p6 k-m3 k-p5 k-m2 s3 d-m1 d-p1
1
0 3
2
0 148 -1 0
0 80 0 1
1
end_operator
begin_operator
move k-p6 k-m3 k-p5 k-m3 s4 d-m1 d-p0
1
0 4
2
0 118 -1 0
0 80 0 1
1
end_operator
begin_operator
move k-p6 k-m3 k-p5 k-m4 s5 d-m1 d-m1
1
0 5
2
0 95 -1 0
0 80 0 1
1
end_operator
begin_operator
move k-p6 k-m3 k-p6 k-m2 s2 d-p0 d-p1
1
0 2
2
0 99 -1 0
0 80 0 1
1
end_operator
begin_operator
move k-p6 k-m3 k-p6 k-m4 s6 d-p0 d-m1
1
0 6
2
0 80 0 1
0 59 -1 0
1
end_operator
begin_operator
move k-p6 k-m3 k-p7 k-m2 s1 d-p1 d-p1
1
0 1
2
0 80 0 1
0 61 -1 0
1
end_operator
begin_operator
move k-p6 k-m3 k-p7 k-m3 s0 d-p1 d-p0
1
0 0
2
0 80 0 1
0 43 -1 0
1
end_operator
begin_operator
move k-p6 k-m3 k-p7 k-m4 s7 d-p1 d-m1
1
0 7
2
0 80 0 1
0 24 -1 0
1
end_operator
begin_operator
move k-p6 k-m4 k-p5 k-m3 s3 d-m1 d-p1
1
0 3
2
0 118 -1 0
0 59 0 1
1
end_operator
begin_operator
move k-p6 k-m4 k-p5 k-m4 s4 d-m1 d-p0
1
0 4
2
0 95 -1 0
0 59 0 1
1
end_operator
begin_operator
move k-p6 k-m4 k-p5 k-m5 s5 d-m1 d-m1
1
0 5
2
0 60 -1 0
0 59 0 1
1
end_operator
begin_operator
move k-p6 k-m4 k-p6 k-m3 s2 d-p0 d-p1
1
0 2
2
0 80 -1 0
0 59 0 1
1
end_operator
begin_operator
move k-p6 k-m4 k-p6 k-m5 s6 d-p0 d-m1
1
0 6
2
0 59 0 1
0 39 -1 0
1
end_operator
begin_operator
move k-p6 k-m4 k-p7 k-m3 s1 d-p1 d-p1
1
0 1
2
0 59 0 1
0 43 -1 0
1
end_operator
begin_operator
move k-p6 k-m4 k-p7 k-m4 s0 d-p1 d-p0
1
0 0
2
0 59 0 1
0 24 -1 0
1
end_operator
begin_operator
move k-p6 k-m5 k-p5 k-m4 s3 d-m1 d-p1
1
0 3
2
0 95 -1 0
0 39 0 1
1
end_operator
begin_operator
move k-p6 k-m5 k-p5 k-m5 s4 d-m1 d-p0
1
0 4
2
0 60 -1 0
0 39 0 1
1
end_operator
begin_operator
move k-p6 k-m5 k-p5 k-m6 s5 d-m1 d-m1
1
0 5
2
0 38 -1 0
0 39 0 1
1
end_operator
begin_operator
move k-p6 k-m5 k-p6 k-m4 s2 d-p0 d-p1
1
0 2
2
0 59 -1 0
0 39 0 1
1
end_operator
begin_operator
move k-p6 k-m5 k-p7 k-m4 s1 d-p1 d-p1
1
0 1
2
0 39 0 1
0 24 -1 0
1
end_operator
begin_operator
move k-p6 k-p0 k-p5 k-m1 s5 d-m1 d-m1
1
0 5
2
0 157 -1 0
0 124 0 1
1
end_operator
begin_operator
move k-p6 k-p0 k-p5 k-p0 s4 d-m1 d-p0
1
0 4
2
0 161 -1 0
0 124 0 1
1
end_operator
begin_operator
move k-p6 k-p0 k-p5 k-p1 s3 d-m1 d-p1
1
0 3
2
0 165 -1 0
0 124 0 1
1
end_operator
begin_operator
move k-p6 k-p0 k-p6 k-m1 s6 d-p0 d-m1
1
0 6
2
0 120 -1 0
0 124 0 1
1
end_operator
begin_operator
move k-p6 k-p0 k-p6 k-p1 s2 d-p0 d-p1
1
0 2
2
0 124 0 1
0 123 -1 0
1
end_operator
begin_operator
move k-p6 k-p0 k-p7 k-m1 s7 d-p1 d-m1
1
0 7
2
0 124 0 1
0 81 -1 0
1
end_operator
begin_operator
move k-p6 k-p0 k-p7 k-p0 s0 d-p1 d-p0
1
0 0
2
0 124 0 1
0 84 -1 0
1
end_operator
begin_operator
move k-p6 k-p0 k-p7 k-p1 s1 d-p1 d-p1
1
0 1
2
0 124 0 1
0 83 -1 0
1
end_operator
begin_operator
move k-p6 k-p1 k-p5 k-p0 s5 d-m1 d-m1
1
0 5
2
0 161 -1 0
0 123 0 1
1
end_operator
begin_operator
move k-p6 k-p1 k-p5 k-p1 s4 d-m1 d-p0
1
0 4
2
0 165 -1 0
0 123 0 1
1
end_operator
begin_operator
move k-p6 k-p1 k-p5 k-p2 s3 d-m1 d-p1
1
0 3
2
0 166 -1 0
0 123 0 1
1
end_operator
begin_operator
move k-p6 k-p1 k-p6 k-p0 s6 d-p0 d-m1
1
0 6
2
0 124 -1 0
0 123 0 1
1
end_operator
begin_operator
move k-p6 k-p1 k-p6 k-p2 s2 d-p0 d-p1
1
0 2
2
0 123 0 1
0 100 -1 0
1
end_operator
begin_operator
move k-p6 k-p1 k-p7 k-p0 s7 d-p1 d-m1
1
0 7
2
0 123 0 1
0 84 -1 0
1
end_operator
begin_operator
move k-p6 k-p1 k-p7 k-p1 s0 d-p1 d-p0
1
0 0
2
0 123 0 1
0 83 -1 0
1
end_operator
begin_operator
move k-p6 k-p1 k-p7 k-p2 s1 d-p1 d-p1
1
0 1
2
0 123 0 1
0 64 -1 0
1
end_operator
begin_operator
move k-p6 k-p2 k-p5 k-p1 s5 d-m1 d-m1
1
0 5
2
0 165 -1 0
0 100 0 1
1
end_operator
begin_operator
move k-p6 k-p2 k-p5 k-p2 s4 d-m1 d-p0
1
0 4
2
0 166 -1 0
0 100 0 1
1
end_operator
begin_operator
move k-p6 k-p2 k-p5 k-p3 s3 d-m1 d-p1
1
0 3
2
0 121 -1 0
0 100 0 1
1
end_operator
begin_operator
move k-p6 k-p2 k-p6 k-p1 s6 d-p0 d-m1
1
0 6
2
0 123 -1 0
0 100 0 1
1
end_operator
begin_operator
move k-p6 k-p2 k-p6 k-p3 s2 d-p0 d-p1
1
0 2
2
0 100 0 1
0 82 -1 0
1
end_operator
begin_operator
move k-p6 k-p2 k-p7 k-p1 s7 d-p1 d-m1
1
0 7
2
0 100 0 1
0 83 -1 0
1
end_operator
begin_operator
move k-p6 k-p2 k-p7 k-p2 s0 d-p1 d-p0
1
0 0
2
0 100 0 1
0 64 -1 0
1
end_operator
begin_operator
move k-p6 k-p2 k-p7 k-p3 s1 d-p1 d-p1
1
0 1
2
0 100 0 1
0 44 -1 0
1
end_operator
begin_operator
move k-p6 k-p3 k-p5 k-p2 s5 d-m1 d-m1
1
0 5
2
0 166 -1 0
0 82 0 1
1
end_operator
begin_operator
move k-p6 k-p3 k-p5 k-p3 s4 d-m1 d-p0
1
0 4
2
0 121 -1 0
0 82 0 1
1
end_operator
begin_operator
move k-p6 k-p3 k-p5 k-p4 s3 d-m1 d-p1
1
0 3
2
0 98 -1 0
0 82 0 1
1
end_operator
begin_operator
move k-p6 k-p3 k-p6 k-p2 s6 d-p0 d-m1
1
0 6
2
0 100 -1 0
0 82 0 1
1
end_operator
begin_operator
move k-p6 k-p3 k-p6 k-p4 s2 d-p0 d-p1
1
0 2
2
0 82 0 1
0 62 -1 0
1
end_operator
begin_operator
move k-p6 k-p3 k-p7 k-p2 s7 d-p1 d-m1
1
0 7
2
0 82 0 1
0 64 -1 0
1
end_operator
begin_operator
move k-p6 k-p3 k-p7 k-p3 s0 d-p1 d-p0
1
0 0
2
0 82 0 1
0 44 -1 0
1
end_operator
begin_operator
move k-p6 k-p3 k-p7 k-p4 s1 d-p1 d-p1
1
0 1
2
0 82 0 1
0 25 -1 0
1
end_operator
begin_operator
move k-p6 k-p4 k-p5 k-p3 s5 d-m1 d-m1
1
0 5
2
0 121 -1 0
0 62 0 1
1
end_operator
begin_operator
move k-p6 k-p4 k-p5 k-p4 s4 d-m1 d-p0
1
0 4
2
0 98 -1 0
0 62 0 1
1
end_operator
begin_operator
move k-p6 k-p4 k-p5 k-p5 s3 d-m1 d-p1
1
0 3
2
0 63 -1 0
0 62 0 1
1
end_operator
begin_operator
move k-p6 k-p4 k-p6 k-p3 s6 d-p0 d-m1
1
0 6
2
0 82 -1 0
0 62 0 1
1
end_operator
begin_operator
move k-p6 k-p4 k-p6 k-p5 s2 d-p0 d-p1
1
0 2
2
0 62 0 1
0 42 -1 0
1
end_operator
begin_operator
move k-p6 k-p4 k-p7 k-p3 s7 d-p1 d-m1
1
0 7
2
0 62 0 1
0 44 -1 0
1
end_operator
begin_operator
move k-p6 k-p4 k-p7 k-p4 s0 d-p1 d-p0
1
0 0
2
0 62 0 1
0 25 -1 0
1
end_operator
begin_operator
move k-p6 k-p5 k-p5 k-p4 s5 d-m1 d-m1
1
0 5
2
0 98 -1 0
0 42 0 1
1
end_operator
begin_operator
move k-p6 k-p5 k-p5 k-p5 s4 d-m1 d-p0
1
0 4
2
0 63 -1 0
0 42 0 1
1
end_operator
begin_operator
move k-p6 k-p5 k-p5 k-p6 s3 d-m1 d-p1
1
0 3
2
0 41 -1 0
0 42 0 1
1
end_operator
begin_operator
move k-p6 k-p5 k-p6 k-p4 s6 d-p0 d-m1
1
0 6
2
0 62 -1 0
0 42 0 1
1
end_operator
begin_operator
move k-p6 k-p5 k-p7 k-p4 s7 d-p1 d-m1
1
0 7
2
0 42 0 1
0 25 -1 0
1
end_operator
begin_operator
move k-p7 k-m1 k-p6 k-m1 s4 d-m1 d-p0
1
0 4
2
0 120 -1 0
0 81 0 1
1
end_operator
begin_operator
move k-p7 k-m1 k-p6 k-m2 s5 d-m1 d-m1
1
0 5
2
0 99 -1 0
0 81 0 1
1
end_operator
begin_operator
move k-p7 k-m1 k-p6 k-p0 s3 d-m1 d-p1
1
0 3
2
0 124 -1 0
0 81 0 1
1
end_operator
begin_operator
move k-p7 k-m1 k-p7 k-m2 s6 d-p0 d-m1
1
0 6
2
0 81 0 1
0 61 -1 0
1
end_operator
begin_operator
move k-p7 k-m1 k-p7 k-p0 s2 d-p0 d-p1
1
0 2
2
0 81 0 1
0 84 -1 0
1
end_operator
begin_operator
move k-p7 k-m1 k-p8 k-m1 s0 d-p1 d-p0
1
0 0
2
0 81 0 1
0 27 -1 0
1
end_operator
begin_operator
move k-p7 k-m1 k-p8 k-p0 s1 d-p1 d-p1
1
0 1
2
0 81 0 1
0 28 -1 0
1
end_operator
begin_operator
move k-p7 k-m2 k-p6 k-m1 s3 d-m1 d-p1
1
0 3
2
0 120 -1 0
0 61 0 1
1
end_operator
begin_operator
move k-p7 k-m2 k-p6 k-m2 s4 d-m1 d-p0
1
0 4
2
0 99 -1 0
0 61 0 1
1
end_operator
begin_operator
move k-p7 k-m2 k-p6 k-m3 s5 d-m1 d-m1
1
0 5
2
0 80 -1 0
0 61 0 1
1
end_operator
begin_operator
move k-p7 k-m2 k-p7 k-m1 s2 d-p0 d-p1
1
0 2
2
0 81 -1 0
0 61 0 1
1
end_operator
begin_operator
move k-p7 k-m2 k-p7 k-m3 s6 d-p0 d-m1
1
0 6
2
0 61 0 1
0 43 -1 0
1
end_operator
begin_operator
move k-p7 k-m2 k-p8 k-m1 s1 d-p1 d-p1
1
0 1
2
0 61 0 1
0 27 -1 0
1
end_operator
begin_operator
move k-p7 k-m3 k-p6 k-m2 s3 d-m1 d-p1
1
0 3
2
0 99 -1 0
0 43 0 1
1
end_operator
begin_operator
move k-p7 k-m3 k-p6 k-m3 s4 d-m1 d-p0
1
0 4
2
0 80 -1 0
0 43 0 1
1
end_operator
begin_operator
move k-p7 k-m3 k-p6 k-m4 s5 d-m1 d-m1
1
0 5
2
0 59 -1 0
0 43 0 1
1
end_operator
begin_operator
move k-p7 k-m3 k-p7 k-m2 s2 d-p0 d-p1
1
0 2
2
0 61 -1 0
0 43 0 1
1
end_operator
begin_operator
move k-p7 k-m3 k-p7 k-m4 s6 d-p0 d-m1
1
0 6
2
0 43 0 1
0 24 -1 0
1
end_operator
begin_operator
move k-p7 k-m4 k-p6 k-m3 s3 d-m1 d-p1
1
0 3
2
0 80 -1 0
0 24 0 1
1
end_operator
begin_operator
move k-p7 k-m4 k-p6 k-m4 s4 d-m1 d-p0
1
0 4
2
0 59 -1 0
0 24 0 1
1
end_operator
begin_operator
move k-p7 k-m4 k-p6 k-m5 s5 d-m1 d-m1
1
0 5
2
0 39 -1 0
0 24 0 1
1
end_operator
begin_operator
move k-p7 k-m4 k-p7 k-m3 s2 d-p0 d-p1
1
0 2
2
0 43 -1 0
0 24 0 1
1
end_operator
begin_operator
move k-p7 k-p0 k-p6 k-m1 s5 d-m1 d-m1
1
0 5
2
0 120 -1 0
0 84 0 1
1
end_operator
begin_operator
move k-p7 k-p0 k-p6 k-p0 s4 d-m1 d-p0
1
0 4
2
0 124 -1 0
0 84 0 1
1
end_operator
begin_operator
move k-p7 k-p0 k-p6 k-p1 s3 d-m1 d-p1
1
0 3
2
0 123 -1 0
0 84 0 1
1
end_operator
begin_operator
move k-p7 k-p0 k-p7 k-m1 s6 d-p0 d-m1
1
0 6
2
0 81 -1 0
0 84 0 1
1
end_operator
begin_operator
move k-p7 k-p0 k-p7 k-p1 s2 d-p0 d-p1
1
0 2
2
0 84 0 1
0 83 -1 0
1
end_operator
begin_operator
move k-p7 k-p0 k-p8 k-m1 s7 d-p1 d-m1
1
0 7
2
0 84 0 1
0 27 -1 0
1
end_operator
begin_operator
move k-p7 k-p0 k-p8 k-p0 s0 d-p1 d-p0
1
0 0
2
0 84 0 1
0 28 -1 0
1
end_operator
begin_operator
move k-p7 k-p0 k-p8 k-p1 s1 d-p1 d-p1
1
0 1
2
0 84 0 1
0 26 -1 0
1
end_operator
begin_operator
move k-p7 k-p1 k-p6 k-p0 s5 d-m1 d-m1
1
0 5
2
0 124 -1 0
0 83 0 1
1
end_operator
begin_operator
move k-p7 k-p1 k-p6 k-p1 s4 d-m1 d-p0
1
0 4
2
0 123 -1 0
0 83 0 1
1
end_operator
begin_operator
move k-p7 k-p1 k-p6 k-p2 s3 d-m1 d-p1
1
0 3
2
0 100 -1 0
0 83 0 1
1
end_operator
begin_operator
move k-p7 k-p1 k-p7 k-p0 s6 d-p0 d-m1
1
0 6
2
0 84 -1 0
0 83 0 1
1
end_operator
begin_operator
move k-p7 k-p1 k-p7 k-p2 s2 d-p0 d-p1
1
0 2
2
0 83 0 1
0 64 -1 0
1
end_operator
begin_operator
move k-p7 k-p1 k-p8 k-p0 s7 d-p1 d-m1
1
0 7
2
0 83 0 1
0 28 -1 0
1
end_operator
begin_operator
move k-p7 k-p1 k-p8 k-p1 s0 d-p1 d-p0
1
0 0
2
0 83 0 1
0 26 -1 0
1
end_operator
begin_operator
move k-p7 k-p2 k-p6 k-p1 s5 d-m1 d-m1
1
0 5
2
0 123 -1 0
0 64 0 1
1
end_operator
begin_operator
move k-p7 k-p2 k-p6 k-p2 s4 d-m1 d-p0
1
0 4
2
0 100 -1 0
0 64 0 1
1
end_operator
begin_operator
move k-p7 k-p2 k-p6 k-p3 s3 d-m1 d-p1
1
0 3
2
0 82 -1 0
0 64 0 1
1
end_operator
begin_operator
move k-p7 k-p2 k-p7 k-p1 s6 d-p0 d-m1
1
0 6
2
0 83 -1 0
0 64 0 1
1
end_operator
begin_operator
move k-p7 k-p2 k-p7 k-p3 s2 d-p0 d-p1
1
0 2
2
0 64 0 1
0 44 -1 0
1
end_operator
begin_operator
move k-p7 k-p2 k-p8 k-p1 s7 d-p1 d-m1
1
0 7
2
0 64 0 1
0 26 -1 0
1
end_operator
begin_operator
move k-p7 k-p3 k-p6 k-p2 s5 d-m1 d-m1
1
0 5
2
0 100 -1 0
0 44 0 1
1
end_operator
begin_operator
move k-p7 k-p3 k-p6 k-p3 s4 d-m1 d-p0
1
0 4
2
0 82 -1 0
0 44 0 1
1
end_operator
begin_operator
move k-p7 k-p3 k-p6 k-p4 s3 d-m1 d-p1
1
0 3
2
0 62 -1 0
0 44 0 1
1
end_operator
begin_operator
move k-p7 k-p3 k-p7 k-p2 s6 d-p0 d-m1
1
0 6
2
0 64 -1 0
0 44 0 1
1
end_operator
begin_operator
move k-p7 k-p3 k-p7 k-p4 s2 d-p0 d-p1
1
0 2
2
0 44 0 1
0 25 -1 0
1
end_operator
begin_operator
move k-p7 k-p4 k-p6 k-p3 s5 d-m1 d-m1
1
0 5
2
0 82 -1 0
0 25 0 1
1
end_operator
begin_operator
move k-p7 k-p4 k-p6 k-p4 s4 d-m1 d-p0
1
0 4
2
0 62 -1 0
0 25 0 1
1
end_operator
begin_operator
move k-p7 k-p4 k-p6 k-p5 s3 d-m1 d-p1
1
0 3
2
0 42 -1 0
0 25 0 1
1
end_operator
begin_operator
move k-p7 k-p4 k-p7 k-p3 s6 d-p0 d-m1
1
0 6
2
0 44 -1 0
0 25 0 1
1
end_operator
begin_operator
move k-p8 k-m1 k-p7 k-m1 s4 d-m1 d-p0
1
0 4
2
0 81 -1 0
0 27 0 1
1
end_operator
begin_operator
move k-p8 k-m1 k-p7 k-m2 s5 d-m1 d-m1
1
0 5
2
0 61 -1 0
0 27 0 1
1
end_operator
begin_operator
move k-p8 k-m1 k-p7 k-p0 s3 d-m1 d-p1
1
0 3
2
0 84 -1 0
0 27 0 1
1
end_operator
begin_operator
move k-p8 k-m1 k-p8 k-p0 s2 d-p0 d-p1
1
0 2
2
0 27 0 1
0 28 -1 0
1
end_operator
begin_operator
move k-p8 k-p0 k-p7 k-m1 s5 d-m1 d-m1
1
0 5
2
0 81 -1 0
0 28 0 1
1
end_operator
begin_operator
move k-p8 k-p0 k-p7 k-p0 s4 d-m1 d-p0
1
0 4
2
0 84 -1 0
0 28 0 1
1
end_operator
begin_operator
move k-p8 k-p0 k-p7 k-p1 s3 d-m1 d-p1
1
0 3
2
0 83 -1 0
0 28 0 1
1
end_operator
begin_operator
move k-p8 k-p0 k-p8 k-m1 s6 d-p0 d-m1
1
0 6
2
0 27 -1 0
0 28 0 1
1
end_operator
begin_operator
move k-p8 k-p0 k-p8 k-p1 s2 d-p0 d-p1
1
0 2
2
0 28 0 1
0 26 -1 0
1
end_operator
begin_operator
move k-p8 k-p1 k-p7 k-p0 s5 d-m1 d-m1
1
0 5
2
0 84 -1 0
0 26 0 1
1
end_operator
begin_operator
move k-p8 k-p1 k-p7 k-p1 s4 d-m1 d-p0
1
0 4
2
0 83 -1 0
0 26 0 1
1
end_operator
begin_operator
move k-p8 k-p1 k-p7 k-p2 s3 d-m1 d-p1
1
0 3
2
0 64 -1 0
0 26 0 1
1
end_operator
begin_operator
move k-p8 k-p1 k-p8 k-p0 s6 d-p0 d-m1
1
0 6
2
0 28 -1 0
0 26 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m1 k-p0 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 449 0 1
0 455 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m2 k-p0 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 444 0 1
0 452 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m3 k-p0 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 430 0 1
0 446 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m4 k-p0 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 405 0 1
0 431 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m5 k-p0 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 379 0 1
0 414 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m6 k-p0 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 346 0 1
0 388 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m7 k-p0 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 309 0 1
0 358 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m8 k-p0 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 267 0 1
0 323 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-m9 k-p0 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 218 0 1
0 281 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p0 k-p0 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 454 0 1
0 453 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p1 k-p0 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 450 0 1
0 438 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p2 k-p0 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 435 0 1
0 423 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p3 k-p0 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 419 0 1
0 399 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p4 k-p0 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 393 0 1
0 370 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p5 k-p0 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 364 0 1
0 337 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p6 k-p0 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 332 0 1
0 299 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p7 k-p0 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 290 0 1
0 254 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m1 k-p8 k-p0 k-p9 s1 d-p1 d-p1
2
0 1
1 0
2
0 245 0 1
0 188 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m1 k-m1 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 454 -1 0
0 445 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m2 k-m1 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 449 -1 0
0 433 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m3 k-m1 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 444 -1 0
0 417 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m4 k-m1 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 430 -1 0
0 392 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m5 k-m1 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 405 -1 0
0 363 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m6 k-m1 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 379 -1 0
0 329 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m7 k-m1 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 346 -1 0
0 288 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m8 k-m1 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 309 -1 0
0 243 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-m9 k-m1 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 267 -1 0
0 199 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p0 k-m1 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 450 -1 0
0 447 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p1 k-m1 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 435 -1 0
0 436 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p2 k-m1 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 419 -1 0
0 421 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p3 k-m1 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 393 -1 0
0 406 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p4 k-m1 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 364 -1 0
0 382 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p5 k-m1 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 332 -1 0
0 348 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p6 k-m1 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 290 -1 0
0 311 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p7 k-m1 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 245 -1 0
0 271 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m2 k-p8 k-m1 k-p9 s1 d-p1 d-p1
2
0 1
1 0
2
0 177 -1 0
0 221 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m1 k-m2 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 447 -1 0
0 432 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m2 k-m2 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 445 -1 0
0 418 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m3 k-m2 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 433 -1 0
0 397 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m4 k-m2 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 417 -1 0
0 380 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m5 k-m2 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 392 -1 0
0 347 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m6 k-m2 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 363 -1 0
0 310 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m7 k-m2 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 329 -1 0
0 268 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m8 k-m2 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 288 -1 0
0 219 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-m9 k-m2 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 243 -1 0
0 178 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p0 k-m2 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 436 -1 0
0 434 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p1 k-m2 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 421 -1 0
0 420 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p2 k-m2 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 406 -1 0
0 408 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p3 k-m2 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 382 -1 0
0 394 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p4 k-m2 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 348 -1 0
0 365 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p5 k-m2 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 311 -1 0
0 333 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p6 k-m2 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 271 -1 0
0 291 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m3 k-p7 k-m2 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 221 -1 0
0 246 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m1 k-m3 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 434 -1 0
0 409 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m2 k-m3 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 432 -1 0
0 396 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m3 k-m3 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 418 -1 0
0 381 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m4 k-m3 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 397 -1 0
0 352 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m5 k-m3 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 380 -1 0
0 330 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m6 k-m3 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 347 -1 0
0 289 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m7 k-m3 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 310 -1 0
0 244 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-m8 k-m3 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 268 -1 0
0 200 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p0 k-m3 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 420 -1 0
0 410 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p1 k-m3 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 408 -1 0
0 407 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p2 k-m3 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 394 -1 0
0 395 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p3 k-m3 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 365 -1 0
0 368 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p4 k-m3 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 333 -1 0
0 349 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p5 k-m3 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 291 -1 0
0 312 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p6 k-m3 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 246 -1 0
0 272 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m4 k-p7 k-m3 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 203 -1 0
0 222 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m1 k-m4 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 410 -1 0
0 383 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m2 k-m4 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 409 -1 0
0 366 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m3 k-m4 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 396 -1 0
0 351 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m4 k-m4 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 381 -1 0
0 331 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m5 k-m4 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 352 -1 0
0 295 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m6 k-m4 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 330 -1 0
0 269 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m7 k-m4 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 289 -1 0
0 220 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-m8 k-m4 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 244 -1 0
0 179 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p0 k-m4 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 407 -1 0
0 385 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p1 k-m4 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 395 -1 0
0 384 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p2 k-m4 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 368 -1 0
0 367 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p3 k-m4 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 349 -1 0
0 350 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p4 k-m4 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 312 -1 0
0 316 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p5 k-m4 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 272 -1 0
0 292 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p6 k-m4 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 222 -1 0
0 247 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m5 k-p7 k-m4 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 180 -1 0
0 204 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m1 k-m5 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 385 -1 0
0 353 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m2 k-m5 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 383 -1 0
0 334 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m3 k-m5 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 366 -1 0
0 313 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m4 k-m5 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 351 -1 0
0 294 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m5 k-m5 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 331 -1 0
0 270 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m6 k-m5 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 295 -1 0
0 226 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-m7 k-m5 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 269 -1 0
0 201 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p0 k-m5 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 384 -1 0
0 355 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p1 k-m5 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 367 -1 0
0 354 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p2 k-m5 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 350 -1 0
0 335 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p3 k-m5 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 316 -1 0
0 315 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p4 k-m5 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 292 -1 0
0 293 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p5 k-m5 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 247 -1 0
0 251 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m6 k-p6 k-m5 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 204 -1 0
0 223 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m1 k-m6 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 355 -1 0
0 314 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m2 k-m6 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 353 -1 0
0 296 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m3 k-m6 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 334 -1 0
0 273 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m4 k-m6 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 313 -1 0
0 248 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m5 k-m6 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 294 -1 0
0 225 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-m6 k-m6 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 270 -1 0
0 202 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p0 k-m6 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 354 -1 0
0 318 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p1 k-m6 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 335 -1 0
0 317 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p2 k-m6 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 315 -1 0
0 297 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p3 k-m6 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 293 -1 0
0 275 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p4 k-m6 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 251 -1 0
0 250 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p5 k-m6 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 223 -1 0
0 224 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m7 k-p6 k-m6 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 182 -1 0
0 184 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-m1 k-m7 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 318 -1 0
0 274 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-m2 k-m7 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 314 -1 0
0 249 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-m3 k-m7 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 296 -1 0
0 227 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-m4 k-m7 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 273 -1 0
0 205 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-m5 k-m7 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 248 -1 0
0 181 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p0 k-m7 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 317 -1 0
0 277 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p1 k-m7 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 297 -1 0
0 276 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p2 k-m7 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 275 -1 0
0 252 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p3 k-m7 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 250 -1 0
0 229 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p4 k-m7 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 224 -1 0
0 207 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m8 k-p5 k-m7 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 184 -1 0
0 183 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-m1 k-m8 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 277 -1 0
0 228 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-m2 k-m8 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 274 -1 0
0 206 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-m3 k-m8 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 249 -1 0
0 185 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-p0 k-m8 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 276 -1 0
0 231 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-p1 k-m8 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 252 -1 0
0 230 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-p2 k-m8 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 229 -1 0
0 208 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-m9 k-p3 k-m8 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 207 -1 0
0 186 0 1
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m1 k-p1 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 452 0 1
0 451 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m2 k-p1 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 446 0 1
0 448 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m3 k-p1 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 431 0 1
0 441 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m4 k-p1 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 414 0 1
0 428 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m5 k-p1 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 388 0 1
0 413 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m6 k-p1 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 358 0 1
0 387 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m7 k-p1 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 323 0 1
0 357 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m8 k-p1 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 281 0 1
0 322 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-m9 k-p1 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 233 0 1
0 280 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p0 k-p1 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 455 0 1
0 443 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p1 k-p1 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 453 0 1
0 437 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p2 k-p1 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 438 0 1
0 422 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p3 k-p1 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 423 0 1
0 398 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p4 k-p1 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 399 0 1
0 369 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p5 k-p1 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 370 0 1
0 336 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p6 k-p1 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 337 0 1
0 298 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p7 k-p1 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 299 0 1
0 253 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p0 k-p8 k-p1 k-p9 s1 d-p1 d-p1
2
0 1
1 0
2
0 254 0 1
0 187 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m1 k-p2 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 448 0 1
0 442 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m2 k-p2 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 441 0 1
0 440 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m3 k-p2 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 428 0 1
0 429 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m4 k-p2 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 413 0 1
0 416 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m5 k-p2 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 387 0 1
0 400 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m6 k-p2 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 357 0 1
0 373 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m7 k-p2 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 322 0 1
0 339 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m8 k-p2 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 280 0 1
0 301 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-m9 k-p2 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 232 0 1
0 258 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p0 k-p2 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 451 0 1
0 439 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p1 k-p2 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 443 0 1
0 425 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p2 k-p2 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 437 0 1
0 411 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p3 k-p2 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 422 0 1
0 386 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p4 k-p2 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 398 0 1
0 356 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p5 k-p2 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 369 0 1
0 319 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p6 k-p2 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 336 0 1
0 278 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p1 k-p7 k-p2 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 298 0 1
0 234 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m1 k-p3 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 440 0 1
0 427 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m2 k-p3 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 429 0 1
0 426 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m3 k-p3 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 416 0 1
0 415 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m4 k-p3 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 400 0 1
0 401 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m5 k-p3 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 373 0 1
0 376 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m6 k-p3 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 339 0 1
0 359 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m7 k-p3 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 301 0 1
0 324 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m8 k-p3 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 258 0 1
0 282 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-m9 k-p3 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 209 0 1
0 236 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p0 k-p3 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 442 0 1
0 424 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p1 k-p3 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 439 0 1
0 412 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p2 k-p3 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 425 0 1
0 390 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p3 k-p3 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 411 0 1
0 371 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p4 k-p3 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 386 0 1
0 338 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p5 k-p3 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 356 0 1
0 300 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p6 k-p3 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 319 0 1
0 255 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p2 k-p7 k-p3 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 278 0 1
0 210 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m1 k-p4 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 426 0 1
0 404 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m2 k-p4 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 415 0 1
0 403 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m3 k-p4 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 401 0 1
0 391 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m4 k-p4 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 376 0 1
0 375 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m5 k-p4 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 359 0 1
0 360 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m6 k-p4 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 324 0 1
0 327 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m7 k-p4 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 282 0 1
0 302 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m8 k-p4 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 236 0 1
0 259 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-m9 k-p4 k-m8 s1 d-p1 d-p1
2
0 1
1 0
2
0 189 0 1
0 212 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p0 k-p4 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 427 0 1
0 402 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p1 k-p4 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 424 0 1
0 389 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p2 k-p4 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 412 0 1
0 372 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p3 k-p4 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 390 0 1
0 341 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p4 k-p4 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 371 0 1
0 320 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p5 k-p4 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 338 0 1
0 279 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p6 k-p4 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 300 0 1
0 235 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p3 k-p7 k-p4 k-p8 s1 d-p1 d-p1
2
0 1
1 0
2
0 255 0 1
0 190 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m1 k-p5 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 403 0 1
0 378 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m2 k-p5 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 391 0 1
0 377 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m3 k-p5 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 375 0 1
0 362 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m4 k-p5 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 360 0 1
0 343 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m5 k-p5 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 327 0 1
0 326 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m6 k-p5 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 302 0 1
0 303 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m7 k-p5 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 259 0 1
0 263 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-m8 k-p5 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 212 0 1
0 237 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p0 k-p5 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 404 0 1
0 374 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p1 k-p5 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 402 0 1
0 361 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p2 k-p5 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 389 0 1
0 340 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p3 k-p5 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 372 0 1
0 321 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p4 k-p5 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 341 0 1
0 284 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p5 k-p5 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 320 0 1
0 256 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p4 k-p6 k-p5 k-p7 s1 d-p1 d-p1
2
0 1
1 0
2
0 279 0 1
0 211 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m1 k-p6 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 377 0 1
0 345 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m2 k-p6 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 362 0 1
0 344 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m3 k-p6 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 343 0 1
0 328 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m4 k-p6 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 326 0 1
0 306 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m5 k-p6 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 303 0 1
0 286 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m6 k-p6 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 263 0 1
0 262 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m7 k-p6 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 237 0 1
0 238 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-m8 k-p6 k-m7 s1 d-p1 d-p1
2
0 1
1 0
2
0 191 0 1
0 193 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p0 k-p6 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 378 0 1
0 342 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p1 k-p6 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 374 0 1
0 325 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p2 k-p6 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 361 0 1
0 304 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p3 k-p6 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 340 0 1
0 283 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p4 k-p6 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 321 0 1
0 257 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p5 k-p5 k-p6 k-p6 s1 d-p1 d-p1
2
0 1
1 0
2
0 284 0 1
0 214 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m1 k-p7 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 344 0 1
0 308 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m2 k-p7 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 328 0 1
0 307 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m3 k-p7 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 306 0 1
0 287 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m4 k-p7 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 286 0 1
0 264 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m5 k-p7 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 262 0 1
0 241 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m6 k-p7 k-m5 s1 d-p1 d-p1
2
0 1
1 0
2
0 238 0 1
0 216 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-m7 k-p7 k-m6 s1 d-p1 d-p1
2
0 1
1 0
2
0 193 0 1
0 192 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-p0 k-p7 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 345 0 1
0 305 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-p1 k-p7 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 342 0 1
0 285 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-p2 k-p7 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 325 0 1
0 260 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-p3 k-p7 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 304 0 1
0 239 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p6 k-p4 k-p7 k-p5 s1 d-p1 d-p1
2
0 1
1 0
2
0 283 0 1
0 213 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-m1 k-p8 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 307 0 1
0 266 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-m2 k-p8 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 287 0 1
0 265 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-m3 k-p8 k-m2 s1 d-p1 d-p1
2
0 1
1 0
2
0 264 0 1
0 242 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-m4 k-p8 k-m3 s1 d-p1 d-p1
2
0 1
1 0
2
0 241 0 1
0 217 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-m5 k-p8 k-m4 s1 d-p1 d-p1
2
0 1
1 0
2
0 216 0 1
0 195 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-p0 k-p8 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 308 0 1
0 261 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-p1 k-p8 k-p2 s1 d-p1 d-p1
2
0 1
1 0
2
0 305 0 1
0 240 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-p2 k-p8 k-p3 s1 d-p1 d-p1
2
0 1
1 0
2
0 285 0 1
0 215 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p7 k-p3 k-p8 k-p4 s1 d-p1 d-p1
2
0 1
1 0
2
0 260 0 1
0 194 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p8 k-m1 k-p9 k-p0 s1 d-p1 d-p1
2
0 1
1 0
2
0 265 0 1
0 198 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p8 k-m2 k-p9 k-m1 s1 d-p1 d-p1
2
0 1
1 0
2
0 242 0 1
0 196 -1 0
1
end_operator
begin_operator
push k-m2 k-m2 k-p8 k-p0 k-p9 k-p1 s1 d-p1 d-p1
2
0 1
1 0
2
0 266 0 1
0 197 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m1 k-p0 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 449 0 1
0 446 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m2 k-p0 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 444 0 1
0 431 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m3 k-p0 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 430 0 1
0 414 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m4 k-p0 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 405 0 1
0 388 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m5 k-p0 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 379 0 1
0 358 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m6 k-p0 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 346 0 1
0 323 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m7 k-p0 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 309 0 1
0 281 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-m8 k-p0 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 267 0 1
0 233 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p0 k-p0 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 454 0 1
0 452 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p1 k-p0 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 450 0 1
0 455 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p2 k-p0 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 435 0 1
0 453 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p3 k-p0 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 419 0 1
0 438 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p4 k-p0 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 393 0 1
0 423 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p5 k-p0 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 364 0 1
0 399 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p6 k-p0 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 332 0 1
0 370 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p7 k-p0 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 290 0 1
0 337 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p8 k-p0 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 245 0 1
0 299 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m1 k-p9 k-p0 k-p8 s7 d-p1 d-m1
2
0 7
2 0
2
0 177 0 1
0 254 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m1 k-m1 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 444 -1 0
0 445 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m2 k-m1 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 430 -1 0
0 433 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m3 k-m1 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 405 -1 0
0 417 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m4 k-m1 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 379 -1 0
0 392 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m5 k-m1 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 346 -1 0
0 363 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m6 k-m1 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 309 -1 0
0 329 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m7 k-m1 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 267 -1 0
0 288 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-m8 k-m1 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 218 -1 0
0 243 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p0 k-m1 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 449 -1 0
0 447 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p1 k-m1 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 454 -1 0
0 436 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p2 k-m1 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 450 -1 0
0 421 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p3 k-m1 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 435 -1 0
0 406 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p4 k-m1 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 419 -1 0
0 382 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p5 k-m1 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 393 -1 0
0 348 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p6 k-m1 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 364 -1 0
0 311 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p7 k-m1 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 332 -1 0
0 271 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m2 k-p8 k-m1 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 290 -1 0
0 221 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m1 k-m2 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 433 -1 0
0 432 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m2 k-m2 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 417 -1 0
0 418 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m3 k-m2 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 392 -1 0
0 397 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m4 k-m2 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 363 -1 0
0 380 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m5 k-m2 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 329 -1 0
0 347 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m6 k-m2 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 288 -1 0
0 310 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m7 k-m2 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 243 -1 0
0 268 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-m8 k-m2 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 199 -1 0
0 219 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p0 k-m2 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 445 -1 0
0 434 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p1 k-m2 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 447 -1 0
0 420 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p2 k-m2 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 436 -1 0
0 408 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p3 k-m2 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 421 -1 0
0 394 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p4 k-m2 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 406 -1 0
0 365 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p5 k-m2 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 382 -1 0
0 333 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p6 k-m2 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 348 -1 0
0 291 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p7 k-m2 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 311 -1 0
0 246 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m3 k-p8 k-m2 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 271 -1 0
0 203 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m1 k-m3 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 418 -1 0
0 409 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m2 k-m3 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 397 -1 0
0 396 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m3 k-m3 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 380 -1 0
0 381 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m4 k-m3 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 347 -1 0
0 352 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m5 k-m3 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 310 -1 0
0 330 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m6 k-m3 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 268 -1 0
0 289 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m7 k-m3 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 219 -1 0
0 244 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-m8 k-m3 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 178 -1 0
0 200 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p0 k-m3 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 432 -1 0
0 410 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p1 k-m3 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 434 -1 0
0 407 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p2 k-m3 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 420 -1 0
0 395 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p3 k-m3 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 408 -1 0
0 368 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p4 k-m3 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 394 -1 0
0 349 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p5 k-m3 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 365 -1 0
0 312 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p6 k-m3 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 333 -1 0
0 272 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p7 k-m3 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 291 -1 0
0 222 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m4 k-p8 k-m3 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 246 -1 0
0 180 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m1 k-m4 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 396 -1 0
0 383 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m2 k-m4 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 381 -1 0
0 366 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m3 k-m4 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 352 -1 0
0 351 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m4 k-m4 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 330 -1 0
0 331 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m5 k-m4 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 289 -1 0
0 295 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m6 k-m4 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 244 -1 0
0 269 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-m7 k-m4 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 200 -1 0
0 220 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p0 k-m4 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 409 -1 0
0 385 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p1 k-m4 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 410 -1 0
0 384 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p2 k-m4 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 407 -1 0
0 367 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p3 k-m4 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 395 -1 0
0 350 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p4 k-m4 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 368 -1 0
0 316 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p5 k-m4 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 349 -1 0
0 292 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p6 k-m4 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 312 -1 0
0 247 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m5 k-p7 k-m4 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 272 -1 0
0 204 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m1 k-m5 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 366 -1 0
0 353 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m2 k-m5 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 351 -1 0
0 334 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m3 k-m5 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 331 -1 0
0 313 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m4 k-m5 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 295 -1 0
0 294 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m5 k-m5 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 269 -1 0
0 270 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m6 k-m5 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 220 -1 0
0 226 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-m7 k-m5 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 179 -1 0
0 201 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p0 k-m5 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 383 -1 0
0 355 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p1 k-m5 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 385 -1 0
0 354 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p2 k-m5 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 384 -1 0
0 335 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p3 k-m5 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 367 -1 0
0 315 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p4 k-m5 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 350 -1 0
0 293 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p5 k-m5 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 316 -1 0
0 251 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p6 k-m5 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 292 -1 0
0 223 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m6 k-p7 k-m5 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 247 -1 0
0 182 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m1 k-m6 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 334 -1 0
0 314 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m2 k-m6 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 313 -1 0
0 296 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m3 k-m6 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 294 -1 0
0 273 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m4 k-m6 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 270 -1 0
0 248 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m5 k-m6 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 226 -1 0
0 225 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-m6 k-m6 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 201 -1 0
0 202 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p0 k-m6 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 353 -1 0
0 318 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p1 k-m6 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 355 -1 0
0 317 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p2 k-m6 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 354 -1 0
0 297 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p3 k-m6 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 335 -1 0
0 275 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p4 k-m6 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 315 -1 0
0 250 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p5 k-m6 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 293 -1 0
0 224 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m7 k-p6 k-m6 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 251 -1 0
0 184 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-m1 k-m7 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 296 -1 0
0 274 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-m2 k-m7 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 273 -1 0
0 249 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-m3 k-m7 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 248 -1 0
0 227 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-m4 k-m7 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 225 -1 0
0 205 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-m5 k-m7 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 202 -1 0
0 181 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p0 k-m7 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 314 -1 0
0 277 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p1 k-m7 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 318 -1 0
0 276 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p2 k-m7 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 317 -1 0
0 252 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p3 k-m7 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 297 -1 0
0 229 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p4 k-m7 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 275 -1 0
0 207 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m8 k-p5 k-m7 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 250 -1 0
0 183 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-m1 k-m8 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 249 -1 0
0 228 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-m2 k-m8 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 227 -1 0
0 206 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-m3 k-m8 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 205 -1 0
0 185 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-p0 k-m8 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 274 -1 0
0 231 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-p1 k-m8 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 277 -1 0
0 230 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-p2 k-m8 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 276 -1 0
0 208 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-m9 k-p3 k-m8 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 252 -1 0
0 186 0 1
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m1 k-p1 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 452 0 1
0 441 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m2 k-p1 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 446 0 1
0 428 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m3 k-p1 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 431 0 1
0 413 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m4 k-p1 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 414 0 1
0 387 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m5 k-p1 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 388 0 1
0 357 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m6 k-p1 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 358 0 1
0 322 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m7 k-p1 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 323 0 1
0 280 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-m8 k-p1 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 281 0 1
0 232 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p0 k-p1 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 455 0 1
0 448 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p1 k-p1 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 453 0 1
0 451 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p2 k-p1 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 438 0 1
0 443 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p3 k-p1 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 423 0 1
0 437 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p4 k-p1 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 399 0 1
0 422 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p5 k-p1 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 370 0 1
0 398 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p6 k-p1 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 337 0 1
0 369 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p7 k-p1 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 299 0 1
0 336 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p8 k-p1 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 254 0 1
0 298 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p0 k-p9 k-p1 k-p8 s7 d-p1 d-m1
2
0 7
2 0
2
0 188 0 1
0 253 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m1 k-p2 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 448 0 1
0 429 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m2 k-p2 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 441 0 1
0 416 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m3 k-p2 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 428 0 1
0 400 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m4 k-p2 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 413 0 1
0 373 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m5 k-p2 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 387 0 1
0 339 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m6 k-p2 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 357 0 1
0 301 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m7 k-p2 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 322 0 1
0 258 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-m8 k-p2 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 280 0 1
0 209 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p0 k-p2 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 451 0 1
0 440 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p1 k-p2 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 443 0 1
0 442 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p2 k-p2 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 437 0 1
0 439 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p3 k-p2 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 422 0 1
0 425 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p4 k-p2 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 398 0 1
0 411 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p5 k-p2 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 369 0 1
0 386 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p6 k-p2 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 336 0 1
0 356 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p7 k-p2 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 298 0 1
0 319 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p8 k-p2 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 253 0 1
0 278 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p1 k-p9 k-p2 k-p8 s7 d-p1 d-m1
2
0 7
2 0
2
0 187 0 1
0 234 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m1 k-p3 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 440 0 1
0 415 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m2 k-p3 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 429 0 1
0 401 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m3 k-p3 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 416 0 1
0 376 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m4 k-p3 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 400 0 1
0 359 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m5 k-p3 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 373 0 1
0 324 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m6 k-p3 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 339 0 1
0 282 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m7 k-p3 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 301 0 1
0 236 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-m8 k-p3 k-m9 s7 d-p1 d-m1
2
0 7
2 0
2
0 258 0 1
0 189 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p0 k-p3 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 442 0 1
0 426 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p1 k-p3 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 439 0 1
0 427 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p2 k-p3 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 425 0 1
0 424 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p3 k-p3 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 411 0 1
0 412 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p4 k-p3 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 386 0 1
0 390 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p5 k-p3 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 356 0 1
0 371 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p6 k-p3 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 319 0 1
0 338 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p7 k-p3 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 278 0 1
0 300 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p2 k-p8 k-p3 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 234 0 1
0 255 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m1 k-p4 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 426 0 1
0 391 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m2 k-p4 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 415 0 1
0 375 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m3 k-p4 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 401 0 1
0 360 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m4 k-p4 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 376 0 1
0 327 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m5 k-p4 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 359 0 1
0 302 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m6 k-p4 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 324 0 1
0 259 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-m7 k-p4 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 282 0 1
0 212 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p0 k-p4 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 427 0 1
0 403 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p1 k-p4 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 424 0 1
0 404 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p2 k-p4 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 412 0 1
0 402 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p3 k-p4 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 390 0 1
0 389 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p4 k-p4 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 371 0 1
0 372 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p5 k-p4 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 338 0 1
0 341 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p6 k-p4 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 300 0 1
0 320 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p7 k-p4 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 255 0 1
0 279 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p3 k-p8 k-p4 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 210 0 1
0 235 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m1 k-p5 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 403 0 1
0 362 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m2 k-p5 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 391 0 1
0 343 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m3 k-p5 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 375 0 1
0 326 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m4 k-p5 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 360 0 1
0 303 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m5 k-p5 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 327 0 1
0 263 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m6 k-p5 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 302 0 1
0 237 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-m7 k-p5 k-m8 s7 d-p1 d-m1
2
0 7
2 0
2
0 259 0 1
0 191 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p0 k-p5 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 404 0 1
0 377 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p1 k-p5 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 402 0 1
0 378 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p2 k-p5 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 389 0 1
0 374 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p3 k-p5 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 372 0 1
0 361 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p4 k-p5 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 341 0 1
0 340 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p5 k-p5 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 320 0 1
0 321 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p6 k-p5 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 279 0 1
0 284 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p7 k-p5 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 235 0 1
0 256 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p4 k-p8 k-p5 k-p7 s7 d-p1 d-m1
2
0 7
2 0
2
0 190 0 1
0 211 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m1 k-p6 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 377 0 1
0 328 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m2 k-p6 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 362 0 1
0 306 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m3 k-p6 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 343 0 1
0 286 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m4 k-p6 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 326 0 1
0 262 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m5 k-p6 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 303 0 1
0 238 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-m6 k-p6 k-m7 s7 d-p1 d-m1
2
0 7
2 0
2
0 263 0 1
0 193 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p0 k-p6 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 378 0 1
0 344 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p1 k-p6 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 374 0 1
0 345 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p2 k-p6 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 361 0 1
0 342 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p3 k-p6 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 340 0 1
0 325 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p4 k-p6 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 321 0 1
0 304 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p5 k-p6 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 284 0 1
0 283 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p6 k-p6 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 256 0 1
0 257 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p5 k-p7 k-p6 k-p6 s7 d-p1 d-m1
2
0 7
2 0
2
0 211 0 1
0 214 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-m1 k-p7 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 344 0 1
0 287 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-m2 k-p7 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 328 0 1
0 264 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-m3 k-p7 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 306 0 1
0 241 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-m4 k-p7 k-m5 s7 d-p1 d-m1
2
0 7
2 0
2
0 286 0 1
0 216 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-m5 k-p7 k-m6 s7 d-p1 d-m1
2
0 7
2 0
2
0 262 0 1
0 192 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p0 k-p7 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 345 0 1
0 307 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p1 k-p7 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 342 0 1
0 308 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p2 k-p7 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 325 0 1
0 305 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p3 k-p7 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 304 0 1
0 285 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p4 k-p7 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 283 0 1
0 260 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p5 k-p7 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 257 0 1
0 239 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p6 k-p6 k-p7 k-p5 s7 d-p1 d-m1
2
0 7
2 0
2
0 214 0 1
0 213 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-m1 k-p8 k-m2 s7 d-p1 d-m1
2
0 7
2 0
2
0 307 0 1
0 242 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-m2 k-p8 k-m3 s7 d-p1 d-m1
2
0 7
2 0
2
0 287 0 1
0 217 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-m3 k-p8 k-m4 s7 d-p1 d-m1
2
0 7
2 0
2
0 264 0 1
0 195 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p0 k-p8 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 308 0 1
0 265 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p1 k-p8 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 305 0 1
0 266 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p2 k-p8 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 285 0 1
0 261 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p3 k-p8 k-p2 s7 d-p1 d-m1
2
0 7
2 0
2
0 260 0 1
0 240 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p4 k-p8 k-p3 s7 d-p1 d-m1
2
0 7
2 0
2
0 239 0 1
0 215 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p7 k-p5 k-p8 k-p4 s7 d-p1 d-m1
2
0 7
2 0
2
0 213 0 1
0 194 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p8 k-p0 k-p9 k-m1 s7 d-p1 d-m1
2
0 7
2 0
2
0 266 0 1
0 196 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p8 k-p1 k-p9 k-p0 s7 d-p1 d-m1
2
0 7
2 0
2
0 261 0 1
0 198 -1 0
1
end_operator
begin_operator
push k-m2 k-p2 k-p8 k-p2 k-p9 k-p1 s7 d-p1 d-m1
2
0 7
2 0
2
0 240 0 1
0 197 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m1 k-p0 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 449 0 1
0 452 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m2 k-p0 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 444 0 1
0 446 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m3 k-p0 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 430 0 1
0 431 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m4 k-p0 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 405 0 1
0 414 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m5 k-p0 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 379 0 1
0 388 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m6 k-p0 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 346 0 1
0 358 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m7 k-p0 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 309 0 1
0 323 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m8 k-p0 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 267 0 1
0 281 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-m9 k-p0 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 218 0 1
0 233 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p0 k-p0 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 454 0 1
0 455 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p1 k-p0 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 450 0 1
0 453 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p2 k-p0 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 435 0 1
0 438 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p3 k-p0 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 419 0 1
0 423 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p4 k-p0 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 393 0 1
0 399 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p5 k-p0 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 364 0 1
0 370 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p6 k-p0 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 332 0 1
0 337 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p7 k-p0 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 290 0 1
0 299 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p8 k-p0 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 245 0 1
0 254 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m1 k-p9 k-p0 k-p9 s0 d-p1 d-p0
2
0 0
5 0
2
0 177 0 1
0 188 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m1 k-m1 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 449 -1 0
0 445 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m2 k-m1 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 444 -1 0
0 433 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m3 k-m1 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 430 -1 0
0 417 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m4 k-m1 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 405 -1 0
0 392 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m5 k-m1 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 379 -1 0
0 363 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m6 k-m1 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 346 -1 0
0 329 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m7 k-m1 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 309 -1 0
0 288 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m8 k-m1 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 267 -1 0
0 243 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-m9 k-m1 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 218 -1 0
0 199 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p0 k-m1 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 454 -1 0
0 447 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p1 k-m1 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 450 -1 0
0 436 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p2 k-m1 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 435 -1 0
0 421 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p3 k-m1 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 419 -1 0
0 406 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p4 k-m1 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 393 -1 0
0 382 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p5 k-m1 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 364 -1 0
0 348 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p6 k-m1 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 332 -1 0
0 311 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p7 k-m1 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 290 -1 0
0 271 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m2 k-p8 k-m1 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 245 -1 0
0 221 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m1 k-m2 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 445 -1 0
0 432 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m2 k-m2 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 433 -1 0
0 418 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m3 k-m2 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 417 -1 0
0 397 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m4 k-m2 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 392 -1 0
0 380 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m5 k-m2 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 363 -1 0
0 347 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m6 k-m2 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 329 -1 0
0 310 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m7 k-m2 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 288 -1 0
0 268 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m8 k-m2 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 243 -1 0
0 219 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-m9 k-m2 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 199 -1 0
0 178 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p0 k-m2 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 447 -1 0
0 434 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p1 k-m2 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 436 -1 0
0 420 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p2 k-m2 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 421 -1 0
0 408 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p3 k-m2 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 406 -1 0
0 394 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p4 k-m2 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 382 -1 0
0 365 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p5 k-m2 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 348 -1 0
0 333 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p6 k-m2 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 311 -1 0
0 291 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p7 k-m2 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 271 -1 0
0 246 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m3 k-p8 k-m2 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 221 -1 0
0 203 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m1 k-m3 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 432 -1 0
0 409 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m2 k-m3 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 418 -1 0
0 396 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m3 k-m3 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 397 -1 0
0 381 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m4 k-m3 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 380 -1 0
0 352 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m5 k-m3 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 347 -1 0
0 330 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m6 k-m3 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 310 -1 0
0 289 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m7 k-m3 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 268 -1 0
0 244 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-m8 k-m3 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 219 -1 0
0 200 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p0 k-m3 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 434 -1 0
0 410 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p1 k-m3 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 420 -1 0
0 407 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p2 k-m3 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 408 -1 0
0 395 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p3 k-m3 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 394 -1 0
0 368 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p4 k-m3 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 365 -1 0
0 349 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p5 k-m3 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 333 -1 0
0 312 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p6 k-m3 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 291 -1 0
0 272 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p7 k-m3 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 246 -1 0
0 222 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m4 k-p8 k-m3 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 203 -1 0
0 180 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m1 k-m4 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 409 -1 0
0 383 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m2 k-m4 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 396 -1 0
0 366 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m3 k-m4 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 381 -1 0
0 351 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m4 k-m4 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 352 -1 0
0 331 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m5 k-m4 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 330 -1 0
0 295 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m6 k-m4 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 289 -1 0
0 269 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m7 k-m4 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 244 -1 0
0 220 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-m8 k-m4 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 200 -1 0
0 179 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p0 k-m4 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 410 -1 0
0 385 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p1 k-m4 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 407 -1 0
0 384 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p2 k-m4 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 395 -1 0
0 367 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p3 k-m4 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 368 -1 0
0 350 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p4 k-m4 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 349 -1 0
0 316 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p5 k-m4 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 312 -1 0
0 292 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p6 k-m4 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 272 -1 0
0 247 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m5 k-p7 k-m4 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 222 -1 0
0 204 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m1 k-m5 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 383 -1 0
0 353 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m2 k-m5 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 366 -1 0
0 334 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m3 k-m5 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 351 -1 0
0 313 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m4 k-m5 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 331 -1 0
0 294 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m5 k-m5 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 295 -1 0
0 270 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m6 k-m5 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 269 -1 0
0 226 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-m7 k-m5 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 220 -1 0
0 201 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p0 k-m5 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 385 -1 0
0 355 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p1 k-m5 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 384 -1 0
0 354 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p2 k-m5 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 367 -1 0
0 335 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p3 k-m5 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 350 -1 0
0 315 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p4 k-m5 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 316 -1 0
0 293 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p5 k-m5 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 292 -1 0
0 251 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p6 k-m5 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 247 -1 0
0 223 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m6 k-p7 k-m5 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 204 -1 0
0 182 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m1 k-m6 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 353 -1 0
0 314 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m2 k-m6 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 334 -1 0
0 296 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m3 k-m6 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 313 -1 0
0 273 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m4 k-m6 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 294 -1 0
0 248 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m5 k-m6 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 270 -1 0
0 225 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-m6 k-m6 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 226 -1 0
0 202 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p0 k-m6 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 355 -1 0
0 318 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p1 k-m6 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 354 -1 0
0 317 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p2 k-m6 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 335 -1 0
0 297 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p3 k-m6 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 315 -1 0
0 275 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p4 k-m6 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 293 -1 0
0 250 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p5 k-m6 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 251 -1 0
0 224 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m7 k-p6 k-m6 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 223 -1 0
0 184 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-m1 k-m7 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 314 -1 0
0 274 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-m2 k-m7 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 296 -1 0
0 249 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-m3 k-m7 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 273 -1 0
0 227 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-m4 k-m7 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 248 -1 0
0 205 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-m5 k-m7 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 225 -1 0
0 181 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p0 k-m7 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 318 -1 0
0 277 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p1 k-m7 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 317 -1 0
0 276 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p2 k-m7 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 297 -1 0
0 252 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p3 k-m7 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 275 -1 0
0 229 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p4 k-m7 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 250 -1 0
0 207 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m8 k-p5 k-m7 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 224 -1 0
0 183 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-m1 k-m8 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 274 -1 0
0 228 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-m2 k-m8 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 249 -1 0
0 206 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-m3 k-m8 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 227 -1 0
0 185 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-p0 k-m8 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 277 -1 0
0 231 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-p1 k-m8 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 276 -1 0
0 230 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-p2 k-m8 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 252 -1 0
0 208 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-m9 k-p3 k-m8 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 229 -1 0
0 186 0 1
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m1 k-p1 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 452 0 1
0 448 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m2 k-p1 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 446 0 1
0 441 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m3 k-p1 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 431 0 1
0 428 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m4 k-p1 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 414 0 1
0 413 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m5 k-p1 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 388 0 1
0 387 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m6 k-p1 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 358 0 1
0 357 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m7 k-p1 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 323 0 1
0 322 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m8 k-p1 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 281 0 1
0 280 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-m9 k-p1 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 233 0 1
0 232 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p0 k-p1 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 455 0 1
0 451 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p1 k-p1 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 453 0 1
0 443 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p2 k-p1 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 438 0 1
0 437 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p3 k-p1 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 423 0 1
0 422 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p4 k-p1 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 399 0 1
0 398 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p5 k-p1 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 370 0 1
0 369 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p6 k-p1 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 337 0 1
0 336 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p7 k-p1 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 299 0 1
0 298 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p8 k-p1 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 254 0 1
0 253 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p0 k-p9 k-p1 k-p9 s0 d-p1 d-p0
2
0 0
5 0
2
0 188 0 1
0 187 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m1 k-p2 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 448 0 1
0 440 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m2 k-p2 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 441 0 1
0 429 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m3 k-p2 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 428 0 1
0 416 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m4 k-p2 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 413 0 1
0 400 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m5 k-p2 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 387 0 1
0 373 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m6 k-p2 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 357 0 1
0 339 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m7 k-p2 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 322 0 1
0 301 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m8 k-p2 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 280 0 1
0 258 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-m9 k-p2 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 232 0 1
0 209 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p0 k-p2 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 451 0 1
0 442 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p1 k-p2 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 443 0 1
0 439 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p2 k-p2 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 437 0 1
0 425 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p3 k-p2 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 422 0 1
0 411 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p4 k-p2 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 398 0 1
0 386 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p5 k-p2 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 369 0 1
0 356 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p6 k-p2 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 336 0 1
0 319 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p7 k-p2 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 298 0 1
0 278 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p1 k-p8 k-p2 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 253 0 1
0 234 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m1 k-p3 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 440 0 1
0 426 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m2 k-p3 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 429 0 1
0 415 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m3 k-p3 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 416 0 1
0 401 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m4 k-p3 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 400 0 1
0 376 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m5 k-p3 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 373 0 1
0 359 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m6 k-p3 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 339 0 1
0 324 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m7 k-p3 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 301 0 1
0 282 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m8 k-p3 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 258 0 1
0 236 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-m9 k-p3 k-m9 s0 d-p1 d-p0
2
0 0
5 0
2
0 209 0 1
0 189 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p0 k-p3 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 442 0 1
0 427 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p1 k-p3 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 439 0 1
0 424 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p2 k-p3 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 425 0 1
0 412 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p3 k-p3 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 411 0 1
0 390 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p4 k-p3 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 386 0 1
0 371 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p5 k-p3 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 356 0 1
0 338 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p6 k-p3 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 319 0 1
0 300 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p7 k-p3 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 278 0 1
0 255 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p2 k-p8 k-p3 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 234 0 1
0 210 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m1 k-p4 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 426 0 1
0 403 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m2 k-p4 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 415 0 1
0 391 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m3 k-p4 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 401 0 1
0 375 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m4 k-p4 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 376 0 1
0 360 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m5 k-p4 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 359 0 1
0 327 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m6 k-p4 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 324 0 1
0 302 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m7 k-p4 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 282 0 1
0 259 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-m8 k-p4 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 236 0 1
0 212 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p0 k-p4 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 427 0 1
0 404 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p1 k-p4 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 424 0 1
0 402 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p2 k-p4 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 412 0 1
0 389 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p3 k-p4 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 390 0 1
0 372 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p4 k-p4 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 371 0 1
0 341 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p5 k-p4 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 338 0 1
0 320 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p6 k-p4 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 300 0 1
0 279 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p7 k-p4 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 255 0 1
0 235 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p3 k-p8 k-p4 k-p8 s0 d-p1 d-p0
2
0 0
5 0
2
0 210 0 1
0 190 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m1 k-p5 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 403 0 1
0 377 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m2 k-p5 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 391 0 1
0 362 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m3 k-p5 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 375 0 1
0 343 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m4 k-p5 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 360 0 1
0 326 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m5 k-p5 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 327 0 1
0 303 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m6 k-p5 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 302 0 1
0 263 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m7 k-p5 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 259 0 1
0 237 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-m8 k-p5 k-m8 s0 d-p1 d-p0
2
0 0
5 0
2
0 212 0 1
0 191 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p0 k-p5 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 404 0 1
0 378 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p1 k-p5 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 402 0 1
0 374 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p2 k-p5 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 389 0 1
0 361 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p3 k-p5 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 372 0 1
0 340 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p4 k-p5 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 341 0 1
0 321 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p5 k-p5 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 320 0 1
0 284 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p6 k-p5 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 279 0 1
0 256 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p4 k-p7 k-p5 k-p7 s0 d-p1 d-p0
2
0 0
5 0
2
0 235 0 1
0 211 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m1 k-p6 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 377 0 1
0 344 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m2 k-p6 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 362 0 1
0 328 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m3 k-p6 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 343 0 1
0 306 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m4 k-p6 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 326 0 1
0 286 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m5 k-p6 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 303 0 1
0 262 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m6 k-p6 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 263 0 1
0 238 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-m7 k-p6 k-m7 s0 d-p1 d-p0
2
0 0
5 0
2
0 237 0 1
0 193 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p0 k-p6 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 378 0 1
0 345 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p1 k-p6 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 374 0 1
0 342 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p2 k-p6 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 361 0 1
0 325 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p3 k-p6 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 340 0 1
0 304 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p4 k-p6 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 321 0 1
0 283 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p5 k-p6 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 284 0 1
0 257 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p5 k-p6 k-p6 k-p6 s0 d-p1 d-p0
2
0 0
5 0
2
0 256 0 1
0 214 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m1 k-p7 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 344 0 1
0 307 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m2 k-p7 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 328 0 1
0 287 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m3 k-p7 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 306 0 1
0 264 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m4 k-p7 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 286 0 1
0 241 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m5 k-p7 k-m5 s0 d-p1 d-p0
2
0 0
5 0
2
0 262 0 1
0 216 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-m6 k-p7 k-m6 s0 d-p1 d-p0
2
0 0
5 0
2
0 238 0 1
0 192 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p0 k-p7 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 345 0 1
0 308 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p1 k-p7 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 342 0 1
0 305 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p2 k-p7 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 325 0 1
0 285 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p3 k-p7 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 304 0 1
0 260 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p4 k-p7 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 283 0 1
0 239 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p6 k-p5 k-p7 k-p5 s0 d-p1 d-p0
2
0 0
5 0
2
0 257 0 1
0 213 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-m1 k-p8 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 307 0 1
0 265 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-m2 k-p8 k-m2 s0 d-p1 d-p0
2
0 0
5 0
2
0 287 0 1
0 242 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-m3 k-p8 k-m3 s0 d-p1 d-p0
2
0 0
5 0
2
0 264 0 1
0 217 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-m4 k-p8 k-m4 s0 d-p1 d-p0
2
0 0
5 0
2
0 241 0 1
0 195 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-p0 k-p8 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 308 0 1
0 266 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-p1 k-p8 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 305 0 1
0 261 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-p2 k-p8 k-p2 s0 d-p1 d-p0
2
0 0
5 0
2
0 285 0 1
0 240 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-p3 k-p8 k-p3 s0 d-p1 d-p0
2
0 0
5 0
2
0 260 0 1
0 215 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p7 k-p4 k-p8 k-p4 s0 d-p1 d-p0
2
0 0
5 0
2
0 239 0 1
0 194 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p8 k-m1 k-p9 k-m1 s0 d-p1 d-p0
2
0 0
5 0
2
0 265 0 1
0 196 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p8 k-p0 k-p9 k-p0 s0 d-p1 d-p0
2
0 0
5 0
2
0 266 0 1
0 198 -1 0
1
end_operator
begin_operator
push k-m3 k-p0 k-p8 k-p1 k-p9 k-p1 s0 d-p1 d-p0
2
0 0
5 0
2
0 261 0 1
0 197 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m1 k-m1 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 449 0 1
0 454 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m2 k-m1 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 449 -1 0
0 444 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m3 k-m1 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 444 -1 0
0 430 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m4 k-m1 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 430 -1 0
0 405 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m5 k-m1 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 405 -1 0
0 379 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m6 k-m1 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 379 -1 0
0 346 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m7 k-m1 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 346 -1 0
0 309 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m8 k-m1 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 309 -1 0
0 267 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-m9 k-m1 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 267 -1 0
0 218 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p0 k-m1 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 454 0 1
0 450 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p1 k-m1 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 450 0 1
0 435 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p2 k-m1 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 435 0 1
0 419 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p3 k-m1 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 419 0 1
0 393 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p4 k-m1 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 393 0 1
0 364 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p5 k-m1 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 364 0 1
0 332 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p6 k-m1 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 332 0 1
0 290 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p7 k-m1 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 290 0 1
0 245 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m1 k-p8 k-m1 k-p9 s2 d-p0 d-p1
2
0 2
8 0
2
0 245 0 1
0 177 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m1 k-m2 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 445 0 1
0 447 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m2 k-m2 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 445 -1 0
0 433 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m3 k-m2 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 433 -1 0
0 417 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m4 k-m2 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 417 -1 0
0 392 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m5 k-m2 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 392 -1 0
0 363 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m6 k-m2 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 363 -1 0
0 329 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m7 k-m2 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 329 -1 0
0 288 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m8 k-m2 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 288 -1 0
0 243 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-m9 k-m2 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 243 -1 0
0 199 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p0 k-m2 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 447 0 1
0 436 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p1 k-m2 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 436 0 1
0 421 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p2 k-m2 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 421 0 1
0 406 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p3 k-m2 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 406 0 1
0 382 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p4 k-m2 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 382 0 1
0 348 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p5 k-m2 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 348 0 1
0 311 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p6 k-m2 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 311 0 1
0 271 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m2 k-p7 k-m2 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 271 0 1
0 221 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m1 k-m3 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 432 0 1
0 434 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m2 k-m3 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 432 -1 0
0 418 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m3 k-m3 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 418 -1 0
0 397 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m4 k-m3 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 397 -1 0
0 380 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m5 k-m3 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 380 -1 0
0 347 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m6 k-m3 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 347 -1 0
0 310 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m7 k-m3 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 310 -1 0
0 268 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m8 k-m3 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 268 -1 0
0 219 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-m9 k-m3 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 219 -1 0
0 178 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p0 k-m3 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 434 0 1
0 420 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p1 k-m3 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 420 0 1
0 408 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p2 k-m3 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 408 0 1
0 394 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p3 k-m3 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 394 0 1
0 365 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p4 k-m3 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 365 0 1
0 333 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p5 k-m3 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 333 0 1
0 291 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p6 k-m3 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 291 0 1
0 246 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m3 k-p7 k-m3 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 246 0 1
0 203 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m1 k-m4 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 409 0 1
0 410 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m2 k-m4 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 409 -1 0
0 396 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m3 k-m4 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 396 -1 0
0 381 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m4 k-m4 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 381 -1 0
0 352 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m5 k-m4 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 352 -1 0
0 330 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m6 k-m4 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 330 -1 0
0 289 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m7 k-m4 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 289 -1 0
0 244 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-m8 k-m4 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 244 -1 0
0 200 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p0 k-m4 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 410 0 1
0 407 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p1 k-m4 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 407 0 1
0 395 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p2 k-m4 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 395 0 1
0 368 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p3 k-m4 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 368 0 1
0 349 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p4 k-m4 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 349 0 1
0 312 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p5 k-m4 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 312 0 1
0 272 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p6 k-m4 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 272 0 1
0 222 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m4 k-p7 k-m4 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 222 0 1
0 180 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m1 k-m5 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 383 0 1
0 385 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m2 k-m5 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 383 -1 0
0 366 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m3 k-m5 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 366 -1 0
0 351 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m4 k-m5 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 351 -1 0
0 331 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m5 k-m5 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 331 -1 0
0 295 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m6 k-m5 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 295 -1 0
0 269 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m7 k-m5 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 269 -1 0
0 220 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-m8 k-m5 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 220 -1 0
0 179 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p0 k-m5 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 385 0 1
0 384 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p1 k-m5 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 384 0 1
0 367 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p2 k-m5 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 367 0 1
0 350 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p3 k-m5 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 350 0 1
0 316 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p4 k-m5 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 316 0 1
0 292 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p5 k-m5 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 292 0 1
0 247 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m5 k-p6 k-m5 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 247 0 1
0 204 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m1 k-m6 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 353 0 1
0 355 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m2 k-m6 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 353 -1 0
0 334 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m3 k-m6 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 334 -1 0
0 313 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m4 k-m6 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 313 -1 0
0 294 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m5 k-m6 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 294 -1 0
0 270 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m6 k-m6 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 270 -1 0
0 226 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-m7 k-m6 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 226 -1 0
0 201 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p0 k-m6 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 355 0 1
0 354 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p1 k-m6 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 354 0 1
0 335 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p2 k-m6 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 335 0 1
0 315 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p3 k-m6 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 315 0 1
0 293 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p4 k-m6 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 293 0 1
0 251 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p5 k-m6 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 251 0 1
0 223 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m6 k-p6 k-m6 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 223 0 1
0 182 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m1 k-m7 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 314 0 1
0 318 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m2 k-m7 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 314 -1 0
0 296 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m3 k-m7 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 296 -1 0
0 273 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m4 k-m7 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 273 -1 0
0 248 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m5 k-m7 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 248 -1 0
0 225 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-m6 k-m7 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 225 -1 0
0 202 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p0 k-m7 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 318 0 1
0 317 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p1 k-m7 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 317 0 1
0 297 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p2 k-m7 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 297 0 1
0 275 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p3 k-m7 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 275 0 1
0 250 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p4 k-m7 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 250 0 1
0 224 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m7 k-p5 k-m7 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 224 0 1
0 184 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-m1 k-m8 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 274 0 1
0 277 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-m2 k-m8 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 274 -1 0
0 249 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-m3 k-m8 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 249 -1 0
0 227 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-m4 k-m8 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 227 -1 0
0 205 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-m5 k-m8 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 205 -1 0
0 181 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-p0 k-m8 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 277 0 1
0 276 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-p1 k-m8 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 276 0 1
0 252 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-p2 k-m8 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 252 0 1
0 229 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-p3 k-m8 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 229 0 1
0 207 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m8 k-p4 k-m8 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 207 0 1
0 183 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-m1 k-m9 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 228 0 1
0 231 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-m2 k-m9 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 228 -1 0
0 206 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-m3 k-m9 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 206 -1 0
0 185 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-p0 k-m9 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 231 0 1
0 230 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-p1 k-m9 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 230 0 1
0 208 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-m9 k-p2 k-m9 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 208 0 1
0 186 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m1 k-p0 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 452 0 1
0 455 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m2 k-p0 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 452 -1 0
0 446 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m3 k-p0 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 446 -1 0
0 431 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m4 k-p0 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 431 -1 0
0 414 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m5 k-p0 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 414 -1 0
0 388 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m6 k-p0 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 388 -1 0
0 358 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m7 k-p0 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 358 -1 0
0 323 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m8 k-p0 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 323 -1 0
0 281 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-m9 k-p0 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 281 -1 0
0 233 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p0 k-p0 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 455 0 1
0 453 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p1 k-p0 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 453 0 1
0 438 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p2 k-p0 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 438 0 1
0 423 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p3 k-p0 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 423 0 1
0 399 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p4 k-p0 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 399 0 1
0 370 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p5 k-p0 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 370 0 1
0 337 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p6 k-p0 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 337 0 1
0 299 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p7 k-p0 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 299 0 1
0 254 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p0 k-p8 k-p0 k-p9 s2 d-p0 d-p1
2
0 2
8 0
2
0 254 0 1
0 188 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m1 k-p1 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 448 0 1
0 451 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m2 k-p1 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 448 -1 0
0 441 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m3 k-p1 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 441 -1 0
0 428 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m4 k-p1 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 428 -1 0
0 413 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m5 k-p1 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 413 -1 0
0 387 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m6 k-p1 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 387 -1 0
0 357 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m7 k-p1 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 357 -1 0
0 322 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m8 k-p1 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 322 -1 0
0 280 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-m9 k-p1 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 280 -1 0
0 232 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p0 k-p1 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 451 0 1
0 443 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p1 k-p1 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 443 0 1
0 437 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p2 k-p1 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 437 0 1
0 422 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p3 k-p1 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 422 0 1
0 398 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p4 k-p1 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 398 0 1
0 369 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p5 k-p1 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 369 0 1
0 336 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p6 k-p1 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 336 0 1
0 298 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p7 k-p1 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 298 0 1
0 253 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p1 k-p8 k-p1 k-p9 s2 d-p0 d-p1
2
0 2
8 0
2
0 253 0 1
0 187 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m1 k-p2 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 440 0 1
0 442 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m2 k-p2 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 440 -1 0
0 429 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m3 k-p2 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 429 -1 0
0 416 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m4 k-p2 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 416 -1 0
0 400 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m5 k-p2 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 400 -1 0
0 373 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m6 k-p2 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 373 -1 0
0 339 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m7 k-p2 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 339 -1 0
0 301 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m8 k-p2 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 301 -1 0
0 258 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-m9 k-p2 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 258 -1 0
0 209 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p0 k-p2 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 442 0 1
0 439 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p1 k-p2 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 439 0 1
0 425 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p2 k-p2 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 425 0 1
0 411 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p3 k-p2 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 411 0 1
0 386 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p4 k-p2 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 386 0 1
0 356 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p5 k-p2 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 356 0 1
0 319 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p6 k-p2 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 319 0 1
0 278 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p2 k-p7 k-p2 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 278 0 1
0 234 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m1 k-p3 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 426 0 1
0 427 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m2 k-p3 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 426 -1 0
0 415 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m3 k-p3 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 415 -1 0
0 401 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m4 k-p3 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 401 -1 0
0 376 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m5 k-p3 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 376 -1 0
0 359 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m6 k-p3 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 359 -1 0
0 324 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m7 k-p3 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 324 -1 0
0 282 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m8 k-p3 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 282 -1 0
0 236 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-m9 k-p3 k-m8 s2 d-p0 d-p1
2
0 2
8 0
2
0 236 -1 0
0 189 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p0 k-p3 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 427 0 1
0 424 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p1 k-p3 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 424 0 1
0 412 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p2 k-p3 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 412 0 1
0 390 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p3 k-p3 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 390 0 1
0 371 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p4 k-p3 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 371 0 1
0 338 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p5 k-p3 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 338 0 1
0 300 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p6 k-p3 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 300 0 1
0 255 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p3 k-p7 k-p3 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 255 0 1
0 210 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m1 k-p4 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 403 0 1
0 404 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m2 k-p4 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 403 -1 0
0 391 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m3 k-p4 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 391 -1 0
0 375 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m4 k-p4 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 375 -1 0
0 360 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m5 k-p4 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 360 -1 0
0 327 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m6 k-p4 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 327 -1 0
0 302 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m7 k-p4 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 302 -1 0
0 259 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-m8 k-p4 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 259 -1 0
0 212 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p0 k-p4 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 404 0 1
0 402 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p1 k-p4 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 402 0 1
0 389 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p2 k-p4 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 389 0 1
0 372 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p3 k-p4 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 372 0 1
0 341 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p4 k-p4 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 341 0 1
0 320 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p5 k-p4 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 320 0 1
0 279 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p6 k-p4 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 279 0 1
0 235 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p4 k-p7 k-p4 k-p8 s2 d-p0 d-p1
2
0 2
8 0
2
0 235 0 1
0 190 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m1 k-p5 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 377 0 1
0 378 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m2 k-p5 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 377 -1 0
0 362 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m3 k-p5 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 362 -1 0
0 343 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m4 k-p5 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 343 -1 0
0 326 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m5 k-p5 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 326 -1 0
0 303 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m6 k-p5 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 303 -1 0
0 263 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m7 k-p5 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 263 -1 0
0 237 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-m8 k-p5 k-m7 s2 d-p0 d-p1
2
0 2
8 0
2
0 237 -1 0
0 191 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p0 k-p5 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 378 0 1
0 374 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p1 k-p5 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 374 0 1
0 361 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p2 k-p5 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 361 0 1
0 340 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p3 k-p5 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 340 0 1
0 321 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p4 k-p5 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 321 0 1
0 284 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p5 k-p5 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 284 0 1
0 256 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p5 k-p6 k-p5 k-p7 s2 d-p0 d-p1
2
0 2
8 0
2
0 256 0 1
0 211 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m1 k-p6 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 344 0 1
0 345 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m2 k-p6 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 344 -1 0
0 328 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m3 k-p6 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 328 -1 0
0 306 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m4 k-p6 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 306 -1 0
0 286 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m5 k-p6 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 286 -1 0
0 262 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m6 k-p6 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 262 -1 0
0 238 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-m7 k-p6 k-m6 s2 d-p0 d-p1
2
0 2
8 0
2
0 238 -1 0
0 193 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p0 k-p6 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 345 0 1
0 342 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p1 k-p6 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 342 0 1
0 325 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p2 k-p6 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 325 0 1
0 304 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p3 k-p6 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 304 0 1
0 283 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p4 k-p6 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 283 0 1
0 257 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p6 k-p5 k-p6 k-p6 s2 d-p0 d-p1
2
0 2
8 0
2
0 257 0 1
0 214 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m1 k-p7 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 307 0 1
0 308 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m2 k-p7 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 307 -1 0
0 287 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m3 k-p7 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 287 -1 0
0 264 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m4 k-p7 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 264 -1 0
0 241 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m5 k-p7 k-m4 s2 d-p0 d-p1
2
0 2
8 0
2
0 241 -1 0
0 216 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-m6 k-p7 k-m5 s2 d-p0 d-p1
2
0 2
8 0
2
0 216 -1 0
0 192 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-p0 k-p7 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 308 0 1
0 305 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-p1 k-p7 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 305 0 1
0 285 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-p2 k-p7 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 285 0 1
0 260 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-p3 k-p7 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 260 0 1
0 239 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p7 k-p4 k-p7 k-p5 s2 d-p0 d-p1
2
0 2
8 0
2
0 239 0 1
0 213 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-m1 k-p8 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 265 0 1
0 266 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-m2 k-p8 k-m1 s2 d-p0 d-p1
2
0 2
8 0
2
0 265 -1 0
0 242 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-m3 k-p8 k-m2 s2 d-p0 d-p1
2
0 2
8 0
2
0 242 -1 0
0 217 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-m4 k-p8 k-m3 s2 d-p0 d-p1
2
0 2
8 0
2
0 217 -1 0
0 195 0 1
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-p0 k-p8 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 266 0 1
0 261 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-p1 k-p8 k-p2 s2 d-p0 d-p1
2
0 2
8 0
2
0 261 0 1
0 240 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-p2 k-p8 k-p3 s2 d-p0 d-p1
2
0 2
8 0
2
0 240 0 1
0 215 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p8 k-p3 k-p8 k-p4 s2 d-p0 d-p1
2
0 2
8 0
2
0 215 0 1
0 194 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p9 k-m1 k-p9 k-p0 s2 d-p0 d-p1
2
0 2
8 0
2
0 196 0 1
0 198 -1 0
1
end_operator
begin_operator
push k-p0 k-m3 k-p9 k-p0 k-p9 k-p1 s2 d-p0 d-p1
2
0 2
8 0
2
0 198 0 1
0 197 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m1 k-m1 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 449 0 1
0 444 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m2 k-m1 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 444 0 1
0 430 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m3 k-m1 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 430 0 1
0 405 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m4 k-m1 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 405 0 1
0 379 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m5 k-m1 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 379 0 1
0 346 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m6 k-m1 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 346 0 1
0 309 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m7 k-m1 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 309 0 1
0 267 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-m8 k-m1 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 267 0 1
0 218 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p0 k-m1 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 449 -1 0
0 454 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p1 k-m1 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 454 -1 0
0 450 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p2 k-m1 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 450 -1 0
0 435 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p3 k-m1 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 435 -1 0
0 419 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p4 k-m1 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 419 -1 0
0 393 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p5 k-m1 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 393 -1 0
0 364 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p6 k-m1 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 364 -1 0
0 332 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p7 k-m1 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 332 -1 0
0 290 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p8 k-m1 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 290 -1 0
0 245 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m1 k-p9 k-m1 k-p8 s6 d-p0 d-m1
2
0 6
6 0
2
0 245 -1 0
0 177 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m1 k-m2 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 445 0 1
0 433 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m2 k-m2 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 433 0 1
0 417 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m3 k-m2 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 417 0 1
0 392 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m4 k-m2 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 392 0 1
0 363 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m5 k-m2 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 363 0 1
0 329 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m6 k-m2 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 329 0 1
0 288 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m7 k-m2 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 288 0 1
0 243 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-m8 k-m2 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 243 0 1
0 199 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p0 k-m2 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 445 -1 0
0 447 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p1 k-m2 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 447 -1 0
0 436 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p2 k-m2 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 436 -1 0
0 421 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p3 k-m2 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 421 -1 0
0 406 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p4 k-m2 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 406 -1 0
0 382 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p5 k-m2 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 382 -1 0
0 348 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p6 k-m2 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 348 -1 0
0 311 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p7 k-m2 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 311 -1 0
0 271 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m2 k-p8 k-m2 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 271 -1 0
0 221 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m1 k-m3 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 432 0 1
0 418 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m2 k-m3 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 418 0 1
0 397 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m3 k-m3 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 397 0 1
0 380 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m4 k-m3 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 380 0 1
0 347 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m5 k-m3 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 347 0 1
0 310 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m6 k-m3 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 310 0 1
0 268 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m7 k-m3 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 268 0 1
0 219 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-m8 k-m3 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 219 0 1
0 178 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p0 k-m3 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 432 -1 0
0 434 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p1 k-m3 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 434 -1 0
0 420 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p2 k-m3 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 420 -1 0
0 408 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p3 k-m3 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 408 -1 0
0 394 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p4 k-m3 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 394 -1 0
0 365 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p5 k-m3 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 365 -1 0
0 333 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p6 k-m3 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 333 -1 0
0 291 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p7 k-m3 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 291 -1 0
0 246 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m3 k-p8 k-m3 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 246 -1 0
0 203 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m1 k-m4 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 409 0 1
0 396 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m2 k-m4 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 396 0 1
0 381 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m3 k-m4 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 381 0 1
0 352 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m4 k-m4 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 352 0 1
0 330 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m5 k-m4 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 330 0 1
0 289 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m6 k-m4 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 289 0 1
0 244 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-m7 k-m4 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 244 0 1
0 200 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p0 k-m4 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 409 -1 0
0 410 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p1 k-m4 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 410 -1 0
0 407 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p2 k-m4 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 407 -1 0
0 395 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p3 k-m4 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 395 -1 0
0 368 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p4 k-m4 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 368 -1 0
0 349 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p5 k-m4 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 349 -1 0
0 312 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p6 k-m4 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 312 -1 0
0 272 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p7 k-m4 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 272 -1 0
0 222 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m4 k-p8 k-m4 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 222 -1 0
0 180 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m1 k-m5 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 383 0 1
0 366 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m2 k-m5 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 366 0 1
0 351 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m3 k-m5 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 351 0 1
0 331 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m4 k-m5 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 331 0 1
0 295 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m5 k-m5 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 295 0 1
0 269 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m6 k-m5 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 269 0 1
0 220 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-m7 k-m5 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 220 0 1
0 179 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p0 k-m5 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 383 -1 0
0 385 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p1 k-m5 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 385 -1 0
0 384 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p2 k-m5 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 384 -1 0
0 367 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p3 k-m5 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 367 -1 0
0 350 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p4 k-m5 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 350 -1 0
0 316 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p5 k-m5 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 316 -1 0
0 292 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p6 k-m5 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 292 -1 0
0 247 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m5 k-p7 k-m5 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 247 -1 0
0 204 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m1 k-m6 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 353 0 1
0 334 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m2 k-m6 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 334 0 1
0 313 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m3 k-m6 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 313 0 1
0 294 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m4 k-m6 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 294 0 1
0 270 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m5 k-m6 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 270 0 1
0 226 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-m6 k-m6 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 226 0 1
0 201 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p0 k-m6 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 353 -1 0
0 355 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p1 k-m6 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 355 -1 0
0 354 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p2 k-m6 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 354 -1 0
0 335 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p3 k-m6 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 335 -1 0
0 315 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p4 k-m6 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 315 -1 0
0 293 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p5 k-m6 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 293 -1 0
0 251 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p6 k-m6 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 251 -1 0
0 223 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m6 k-p7 k-m6 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 223 -1 0
0 182 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-m1 k-m7 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 314 0 1
0 296 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-m2 k-m7 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 296 0 1
0 273 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-m3 k-m7 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 273 0 1
0 248 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-m4 k-m7 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 248 0 1
0 225 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-m5 k-m7 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 225 0 1
0 202 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p0 k-m7 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 314 -1 0
0 318 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p1 k-m7 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 318 -1 0
0 317 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p2 k-m7 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 317 -1 0
0 297 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p3 k-m7 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 297 -1 0
0 275 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p4 k-m7 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 275 -1 0
0 250 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p5 k-m7 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 250 -1 0
0 224 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m7 k-p6 k-m7 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 224 -1 0
0 184 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-m1 k-m8 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 274 0 1
0 249 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-m2 k-m8 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 249 0 1
0 227 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-m3 k-m8 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 227 0 1
0 205 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-m4 k-m8 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 205 0 1
0 181 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p0 k-m8 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 274 -1 0
0 277 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p1 k-m8 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 277 -1 0
0 276 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p2 k-m8 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 276 -1 0
0 252 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p3 k-m8 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 252 -1 0
0 229 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p4 k-m8 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 229 -1 0
0 207 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m8 k-p5 k-m8 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 207 -1 0
0 183 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-m1 k-m9 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 228 0 1
0 206 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-m2 k-m9 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 206 0 1
0 185 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-p0 k-m9 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 228 -1 0
0 231 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-p1 k-m9 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 231 -1 0
0 230 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-p2 k-m9 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 230 -1 0
0 208 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-m9 k-p3 k-m9 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 208 -1 0
0 186 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m1 k-p0 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 452 0 1
0 446 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m2 k-p0 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 446 0 1
0 431 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m3 k-p0 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 431 0 1
0 414 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m4 k-p0 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 414 0 1
0 388 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m5 k-p0 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 388 0 1
0 358 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m6 k-p0 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 358 0 1
0 323 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m7 k-p0 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 323 0 1
0 281 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-m8 k-p0 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 281 0 1
0 233 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p0 k-p0 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 452 -1 0
0 455 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p1 k-p0 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 455 -1 0
0 453 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p2 k-p0 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 453 -1 0
0 438 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p3 k-p0 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 438 -1 0
0 423 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p4 k-p0 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 423 -1 0
0 399 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p5 k-p0 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 399 -1 0
0 370 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p6 k-p0 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 370 -1 0
0 337 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p7 k-p0 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 337 -1 0
0 299 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p8 k-p0 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 299 -1 0
0 254 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p0 k-p9 k-p0 k-p8 s6 d-p0 d-m1
2
0 6
6 0
2
0 254 -1 0
0 188 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m1 k-p1 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 448 0 1
0 441 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m2 k-p1 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 441 0 1
0 428 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m3 k-p1 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 428 0 1
0 413 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m4 k-p1 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 413 0 1
0 387 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m5 k-p1 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 387 0 1
0 357 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m6 k-p1 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 357 0 1
0 322 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m7 k-p1 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 322 0 1
0 280 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-m8 k-p1 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 280 0 1
0 232 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p0 k-p1 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 448 -1 0
0 451 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p1 k-p1 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 451 -1 0
0 443 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p2 k-p1 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 443 -1 0
0 437 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p3 k-p1 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 437 -1 0
0 422 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p4 k-p1 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 422 -1 0
0 398 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p5 k-p1 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 398 -1 0
0 369 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p6 k-p1 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 369 -1 0
0 336 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p7 k-p1 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 336 -1 0
0 298 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p8 k-p1 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 298 -1 0
0 253 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p1 k-p9 k-p1 k-p8 s6 d-p0 d-m1
2
0 6
6 0
2
0 253 -1 0
0 187 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m1 k-p2 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 440 0 1
0 429 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m2 k-p2 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 429 0 1
0 416 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m3 k-p2 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 416 0 1
0 400 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m4 k-p2 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 400 0 1
0 373 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m5 k-p2 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 373 0 1
0 339 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m6 k-p2 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 339 0 1
0 301 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m7 k-p2 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 301 0 1
0 258 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-m8 k-p2 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 258 0 1
0 209 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p0 k-p2 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 440 -1 0
0 442 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p1 k-p2 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 442 -1 0
0 439 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p2 k-p2 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 439 -1 0
0 425 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p3 k-p2 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 425 -1 0
0 411 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p4 k-p2 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 411 -1 0
0 386 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p5 k-p2 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 386 -1 0
0 356 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p6 k-p2 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 356 -1 0
0 319 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p7 k-p2 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 319 -1 0
0 278 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p2 k-p8 k-p2 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 278 -1 0
0 234 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m1 k-p3 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 426 0 1
0 415 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m2 k-p3 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 415 0 1
0 401 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m3 k-p3 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 401 0 1
0 376 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m4 k-p3 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 376 0 1
0 359 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m5 k-p3 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 359 0 1
0 324 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m6 k-p3 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 324 0 1
0 282 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m7 k-p3 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 282 0 1
0 236 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-m8 k-p3 k-m9 s6 d-p0 d-m1
2
0 6
6 0
2
0 236 0 1
0 189 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p0 k-p3 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 426 -1 0
0 427 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p1 k-p3 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 427 -1 0
0 424 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p2 k-p3 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 424 -1 0
0 412 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p3 k-p3 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 412 -1 0
0 390 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p4 k-p3 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 390 -1 0
0 371 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p5 k-p3 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 371 -1 0
0 338 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p6 k-p3 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 338 -1 0
0 300 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p7 k-p3 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 300 -1 0
0 255 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p3 k-p8 k-p3 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 255 -1 0
0 210 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m1 k-p4 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 403 0 1
0 391 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m2 k-p4 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 391 0 1
0 375 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m3 k-p4 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 375 0 1
0 360 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m4 k-p4 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 360 0 1
0 327 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m5 k-p4 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 327 0 1
0 302 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m6 k-p4 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 302 0 1
0 259 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-m7 k-p4 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 259 0 1
0 212 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p0 k-p4 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 403 -1 0
0 404 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p1 k-p4 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 404 -1 0
0 402 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p2 k-p4 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 402 -1 0
0 389 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p3 k-p4 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 389 -1 0
0 372 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p4 k-p4 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 372 -1 0
0 341 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p5 k-p4 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 341 -1 0
0 320 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p6 k-p4 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 320 -1 0
0 279 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p7 k-p4 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 279 -1 0
0 235 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p4 k-p8 k-p4 k-p7 s6 d-p0 d-m1
2
0 6
6 0
2
0 235 -1 0
0 190 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m1 k-p5 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 377 0 1
0 362 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m2 k-p5 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 362 0 1
0 343 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m3 k-p5 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 343 0 1
0 326 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m4 k-p5 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 326 0 1
0 303 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m5 k-p5 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 303 0 1
0 263 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m6 k-p5 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 263 0 1
0 237 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-m7 k-p5 k-m8 s6 d-p0 d-m1
2
0 6
6 0
2
0 237 0 1
0 191 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p0 k-p5 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 377 -1 0
0 378 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p1 k-p5 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 378 -1 0
0 374 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p2 k-p5 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 374 -1 0
0 361 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p3 k-p5 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 361 -1 0
0 340 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p4 k-p5 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 340 -1 0
0 321 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p5 k-p5 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 321 -1 0
0 284 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p6 k-p5 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 284 -1 0
0 256 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p5 k-p7 k-p5 k-p6 s6 d-p0 d-m1
2
0 6
6 0
2
0 256 -1 0
0 211 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m1 k-p6 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 344 0 1
0 328 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m2 k-p6 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 328 0 1
0 306 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m3 k-p6 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 306 0 1
0 286 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m4 k-p6 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 286 0 1
0 262 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m5 k-p6 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 262 0 1
0 238 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-m6 k-p6 k-m7 s6 d-p0 d-m1
2
0 6
6 0
2
0 238 0 1
0 193 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p0 k-p6 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 344 -1 0
0 345 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p1 k-p6 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 345 -1 0
0 342 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p2 k-p6 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 342 -1 0
0 325 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p3 k-p6 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 325 -1 0
0 304 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p4 k-p6 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 304 -1 0
0 283 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p5 k-p6 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 283 -1 0
0 257 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p6 k-p6 k-p6 k-p5 s6 d-p0 d-m1
2
0 6
6 0
2
0 257 -1 0
0 214 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-m1 k-p7 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 307 0 1
0 287 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-m2 k-p7 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 287 0 1
0 264 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-m3 k-p7 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 264 0 1
0 241 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-m4 k-p7 k-m5 s6 d-p0 d-m1
2
0 6
6 0
2
0 241 0 1
0 216 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-m5 k-p7 k-m6 s6 d-p0 d-m1
2
0 6
6 0
2
0 216 0 1
0 192 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p0 k-p7 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 307 -1 0
0 308 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p1 k-p7 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 308 -1 0
0 305 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p2 k-p7 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 305 -1 0
0 285 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p3 k-p7 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 285 -1 0
0 260 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p4 k-p7 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 260 -1 0
0 239 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p7 k-p5 k-p7 k-p4 s6 d-p0 d-m1
2
0 6
6 0
2
0 239 -1 0
0 213 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-m1 k-p8 k-m2 s6 d-p0 d-m1
2
0 6
6 0
2
0 265 0 1
0 242 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-m2 k-p8 k-m3 s6 d-p0 d-m1
2
0 6
6 0
2
0 242 0 1
0 217 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-m3 k-p8 k-m4 s6 d-p0 d-m1
2
0 6
6 0
2
0 217 0 1
0 195 -1 0
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-p0 k-p8 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 265 -1 0
0 266 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-p1 k-p8 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 266 -1 0
0 261 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-p2 k-p8 k-p1 s6 d-p0 d-m1
2
0 6
6 0
2
0 261 -1 0
0 240 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-p3 k-p8 k-p2 s6 d-p0 d-m1
2
0 6
6 0
2
0 240 -1 0
0 215 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p8 k-p4 k-p8 k-p3 s6 d-p0 d-m1
2
0 6
6 0
2
0 215 -1 0
0 194 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p9 k-p0 k-p9 k-m1 s6 d-p0 d-m1
2
0 6
6 0
2
0 196 -1 0
0 198 0 1
1
end_operator
begin_operator
push k-p0 k-p3 k-p9 k-p1 k-p9 k-p0 s6 d-p0 d-m1
2
0 6
6 0
2
0 198 -1 0
0 197 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m1 k-m2 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 449 0 1
0 447 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m2 k-m2 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 444 0 1
0 445 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m3 k-m2 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 430 0 1
0 433 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m4 k-m2 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 405 0 1
0 417 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m5 k-m2 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 379 0 1
0 392 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m6 k-m2 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 346 0 1
0 363 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m7 k-m2 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 309 0 1
0 329 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m8 k-m2 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 267 0 1
0 288 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-m9 k-m2 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 218 0 1
0 243 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p0 k-m2 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 454 0 1
0 436 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p1 k-m2 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 450 0 1
0 421 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p2 k-m2 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 435 0 1
0 406 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p3 k-m2 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 419 0 1
0 382 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p4 k-m2 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 393 0 1
0 348 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p5 k-m2 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 364 0 1
0 311 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p6 k-m2 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 332 0 1
0 271 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m1 k-p7 k-m2 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 290 0 1
0 221 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m1 k-m3 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 445 0 1
0 434 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m2 k-m3 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 433 0 1
0 432 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m3 k-m3 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 417 0 1
0 418 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m4 k-m3 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 392 0 1
0 397 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m5 k-m3 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 363 0 1
0 380 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m6 k-m3 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 329 0 1
0 347 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m7 k-m3 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 288 0 1
0 310 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m8 k-m3 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 243 0 1
0 268 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-m9 k-m3 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 199 0 1
0 219 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p0 k-m3 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 447 0 1
0 420 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p1 k-m3 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 436 0 1
0 408 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p2 k-m3 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 421 0 1
0 394 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p3 k-m3 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 406 0 1
0 365 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p4 k-m3 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 382 0 1
0 333 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p5 k-m3 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 348 0 1
0 291 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p6 k-m3 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 311 0 1
0 246 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m2 k-p7 k-m3 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 271 0 1
0 203 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m1 k-m4 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 432 0 1
0 410 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m2 k-m4 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 418 0 1
0 409 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m3 k-m4 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 397 0 1
0 396 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m4 k-m4 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 380 0 1
0 381 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m5 k-m4 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 347 0 1
0 352 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m6 k-m4 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 310 0 1
0 330 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m7 k-m4 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 268 0 1
0 289 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m8 k-m4 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 219 0 1
0 244 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-m9 k-m4 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 178 0 1
0 200 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p0 k-m4 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 434 0 1
0 407 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p1 k-m4 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 420 0 1
0 395 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p2 k-m4 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 408 0 1
0 368 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p3 k-m4 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 394 0 1
0 349 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p4 k-m4 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 365 0 1
0 312 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p5 k-m4 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 333 0 1
0 272 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p6 k-m4 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 291 0 1
0 222 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m3 k-p7 k-m4 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 246 0 1
0 180 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m1 k-m5 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 409 0 1
0 385 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m2 k-m5 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 396 0 1
0 383 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m3 k-m5 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 381 0 1
0 366 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m4 k-m5 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 352 0 1
0 351 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m5 k-m5 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 330 0 1
0 331 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m6 k-m5 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 289 0 1
0 295 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m7 k-m5 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 244 0 1
0 269 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-m8 k-m5 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 200 0 1
0 220 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p0 k-m5 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 410 0 1
0 384 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p1 k-m5 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 407 0 1
0 367 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p2 k-m5 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 395 0 1
0 350 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p3 k-m5 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 368 0 1
0 316 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p4 k-m5 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 349 0 1
0 292 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p5 k-m5 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 312 0 1
0 247 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m4 k-p6 k-m5 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 272 0 1
0 204 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m1 k-m6 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 383 0 1
0 355 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m2 k-m6 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 366 0 1
0 353 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m3 k-m6 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 351 0 1
0 334 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m4 k-m6 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 331 0 1
0 313 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m5 k-m6 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 295 0 1
0 294 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m6 k-m6 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 269 0 1
0 270 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m7 k-m6 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 220 0 1
0 226 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-m8 k-m6 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 179 0 1
0 201 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p0 k-m6 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 385 0 1
0 354 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p1 k-m6 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 384 0 1
0 335 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p2 k-m6 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 367 0 1
0 315 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p3 k-m6 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 350 0 1
0 293 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p4 k-m6 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 316 0 1
0 251 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p5 k-m6 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 292 0 1
0 223 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m5 k-p6 k-m6 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 247 0 1
0 182 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m1 k-m7 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 353 0 1
0 318 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m2 k-m7 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 334 0 1
0 314 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m3 k-m7 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 313 0 1
0 296 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m4 k-m7 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 294 0 1
0 273 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m5 k-m7 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 270 0 1
0 248 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m6 k-m7 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 226 0 1
0 225 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-m7 k-m7 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 201 0 1
0 202 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p0 k-m7 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 355 0 1
0 317 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p1 k-m7 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 354 0 1
0 297 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p2 k-m7 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 335 0 1
0 275 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p3 k-m7 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 315 0 1
0 250 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p4 k-m7 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 293 0 1
0 224 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m6 k-p5 k-m7 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 251 0 1
0 184 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m1 k-m8 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 314 0 1
0 277 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m2 k-m8 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 296 0 1
0 274 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m3 k-m8 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 273 0 1
0 249 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m4 k-m8 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 248 0 1
0 227 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m5 k-m8 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 225 0 1
0 205 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-m6 k-m8 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 202 0 1
0 181 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-p0 k-m8 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 318 0 1
0 276 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-p1 k-m8 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 317 0 1
0 252 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-p2 k-m8 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 297 0 1
0 229 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-p3 k-m8 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 275 0 1
0 207 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m7 k-p4 k-m8 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 250 0 1
0 183 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-m1 k-m9 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 274 0 1
0 231 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-m2 k-m9 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 249 0 1
0 228 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-m3 k-m9 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 227 0 1
0 206 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-m4 k-m9 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 205 0 1
0 185 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-p0 k-m9 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 277 0 1
0 230 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-p1 k-m9 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 276 0 1
0 208 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-m8 k-p2 k-m9 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 252 0 1
0 186 -1 0
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m1 k-m1 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 454 -1 0
0 452 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m2 k-m1 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 449 -1 0
0 446 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m3 k-m1 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 444 -1 0
0 431 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m4 k-m1 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 430 -1 0
0 414 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m5 k-m1 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 405 -1 0
0 388 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m6 k-m1 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 379 -1 0
0 358 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m7 k-m1 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 346 -1 0
0 323 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m8 k-m1 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 309 -1 0
0 281 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-m9 k-m1 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 267 -1 0
0 233 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p0 k-m1 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 450 -1 0
0 455 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p1 k-m1 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 435 -1 0
0 453 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p2 k-m1 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 419 -1 0
0 438 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p3 k-m1 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 393 -1 0
0 423 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p4 k-m1 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 364 -1 0
0 399 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p5 k-m1 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 332 -1 0
0 370 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p6 k-m1 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 290 -1 0
0 337 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p7 k-m1 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 245 -1 0
0 299 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p0 k-p8 k-m1 k-p9 s3 d-m1 d-p1
2
0 3
4 0
2
0 177 -1 0
0 254 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m1 k-p0 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 455 -1 0
0 448 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m2 k-p0 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 452 -1 0
0 441 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m3 k-p0 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 446 -1 0
0 428 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m4 k-p0 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 431 -1 0
0 413 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m5 k-p0 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 414 -1 0
0 387 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m6 k-p0 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 388 -1 0
0 357 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m7 k-p0 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 358 -1 0
0 322 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m8 k-p0 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 323 -1 0
0 280 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-m9 k-p0 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 281 -1 0
0 232 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p0 k-p0 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 453 -1 0
0 451 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p1 k-p0 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 438 -1 0
0 443 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p2 k-p0 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 423 -1 0
0 437 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p3 k-p0 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 399 -1 0
0 422 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p4 k-p0 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 370 -1 0
0 398 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p5 k-p0 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 337 -1 0
0 369 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p6 k-p0 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 299 -1 0
0 336 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p7 k-p0 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 254 -1 0
0 298 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p1 k-p8 k-p0 k-p9 s3 d-m1 d-p1
2
0 3
4 0
2
0 188 -1 0
0 253 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m1 k-p1 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 451 -1 0
0 440 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m2 k-p1 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 448 -1 0
0 429 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m3 k-p1 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 441 -1 0
0 416 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m4 k-p1 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 428 -1 0
0 400 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m5 k-p1 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 413 -1 0
0 373 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m6 k-p1 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 387 -1 0
0 339 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m7 k-p1 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 357 -1 0
0 301 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m8 k-p1 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 322 -1 0
0 258 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-m9 k-p1 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 280 -1 0
0 209 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p0 k-p1 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 443 -1 0
0 442 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p1 k-p1 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 437 -1 0
0 439 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p2 k-p1 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 422 -1 0
0 425 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p3 k-p1 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 398 -1 0
0 411 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p4 k-p1 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 369 -1 0
0 386 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p5 k-p1 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 336 -1 0
0 356 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p6 k-p1 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 298 -1 0
0 319 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p7 k-p1 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 253 -1 0
0 278 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p2 k-p8 k-p1 k-p9 s3 d-m1 d-p1
2
0 3
4 0
2
0 187 -1 0
0 234 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m1 k-p2 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 442 -1 0
0 426 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m2 k-p2 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 440 -1 0
0 415 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m3 k-p2 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 429 -1 0
0 401 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m4 k-p2 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 416 -1 0
0 376 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m5 k-p2 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 400 -1 0
0 359 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m6 k-p2 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 373 -1 0
0 324 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m7 k-p2 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 339 -1 0
0 282 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m8 k-p2 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 301 -1 0
0 236 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-m9 k-p2 k-m8 s3 d-m1 d-p1
2
0 3
4 0
2
0 258 -1 0
0 189 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p0 k-p2 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 439 -1 0
0 427 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p1 k-p2 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 425 -1 0
0 424 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p2 k-p2 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 411 -1 0
0 412 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p3 k-p2 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 386 -1 0
0 390 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p4 k-p2 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 356 -1 0
0 371 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p5 k-p2 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 319 -1 0
0 338 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p6 k-p2 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 278 -1 0
0 300 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p3 k-p7 k-p2 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 234 -1 0
0 255 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m1 k-p3 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 427 -1 0
0 403 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m2 k-p3 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 426 -1 0
0 391 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m3 k-p3 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 415 -1 0
0 375 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m4 k-p3 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 401 -1 0
0 360 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m5 k-p3 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 376 -1 0
0 327 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m6 k-p3 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 359 -1 0
0 302 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m7 k-p3 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 324 -1 0
0 259 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-m8 k-p3 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 282 -1 0
0 212 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p0 k-p3 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 424 -1 0
0 404 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p1 k-p3 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 412 -1 0
0 402 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p2 k-p3 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 390 -1 0
0 389 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p3 k-p3 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 371 -1 0
0 372 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p4 k-p3 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 338 -1 0
0 341 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p5 k-p3 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 300 -1 0
0 320 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p6 k-p3 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 255 -1 0
0 279 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p4 k-p7 k-p3 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 210 -1 0
0 235 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m1 k-p4 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 404 -1 0
0 377 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m2 k-p4 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 403 -1 0
0 362 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m3 k-p4 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 391 -1 0
0 343 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m4 k-p4 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 375 -1 0
0 326 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m5 k-p4 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 360 -1 0
0 303 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m6 k-p4 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 327 -1 0
0 263 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m7 k-p4 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 302 -1 0
0 237 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-m8 k-p4 k-m7 s3 d-m1 d-p1
2
0 3
4 0
2
0 259 -1 0
0 191 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p0 k-p4 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 402 -1 0
0 378 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p1 k-p4 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 389 -1 0
0 374 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p2 k-p4 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 372 -1 0
0 361 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p3 k-p4 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 341 -1 0
0 340 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p4 k-p4 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 320 -1 0
0 321 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p5 k-p4 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 279 -1 0
0 284 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p6 k-p4 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 235 -1 0
0 256 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p5 k-p7 k-p4 k-p8 s3 d-m1 d-p1
2
0 3
4 0
2
0 190 -1 0
0 211 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m1 k-p5 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 378 -1 0
0 344 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m2 k-p5 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 377 -1 0
0 328 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m3 k-p5 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 362 -1 0
0 306 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m4 k-p5 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 343 -1 0
0 286 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m5 k-p5 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 326 -1 0
0 262 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m6 k-p5 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 303 -1 0
0 238 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-m7 k-p5 k-m6 s3 d-m1 d-p1
2
0 3
4 0
2
0 263 -1 0
0 193 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p0 k-p5 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 374 -1 0
0 345 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p1 k-p5 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 361 -1 0
0 342 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p2 k-p5 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 340 -1 0
0 325 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p3 k-p5 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 321 -1 0
0 304 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p4 k-p5 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 284 -1 0
0 283 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p5 k-p5 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 256 -1 0
0 257 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p6 k-p6 k-p5 k-p7 s3 d-m1 d-p1
2
0 3
4 0
2
0 211 -1 0
0 214 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m1 k-p6 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 345 -1 0
0 307 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m2 k-p6 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 344 -1 0
0 287 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m3 k-p6 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 328 -1 0
0 264 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m4 k-p6 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 306 -1 0
0 241 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m5 k-p6 k-m4 s3 d-m1 d-p1
2
0 3
4 0
2
0 286 -1 0
0 216 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-m6 k-p6 k-m5 s3 d-m1 d-p1
2
0 3
4 0
2
0 262 -1 0
0 192 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p0 k-p6 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 342 -1 0
0 308 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p1 k-p6 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 325 -1 0
0 305 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p2 k-p6 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 304 -1 0
0 285 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p3 k-p6 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 283 -1 0
0 260 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p4 k-p6 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 257 -1 0
0 239 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p7 k-p5 k-p6 k-p6 s3 d-m1 d-p1
2
0 3
4 0
2
0 214 -1 0
0 213 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-m1 k-p7 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 308 -1 0
0 265 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-m2 k-p7 k-m1 s3 d-m1 d-p1
2
0 3
4 0
2
0 307 -1 0
0 242 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-m3 k-p7 k-m2 s3 d-m1 d-p1
2
0 3
4 0
2
0 287 -1 0
0 217 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-m4 k-p7 k-m3 s3 d-m1 d-p1
2
0 3
4 0
2
0 264 -1 0
0 195 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-p0 k-p7 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 305 -1 0
0 266 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-p1 k-p7 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 285 -1 0
0 261 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-p2 k-p7 k-p3 s3 d-m1 d-p1
2
0 3
4 0
2
0 260 -1 0
0 240 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-p3 k-p7 k-p4 s3 d-m1 d-p1
2
0 3
4 0
2
0 239 -1 0
0 215 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p8 k-p4 k-p7 k-p5 s3 d-m1 d-p1
2
0 3
4 0
2
0 213 -1 0
0 194 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p9 k-m1 k-p8 k-p0 s3 d-m1 d-p1
2
0 3
4 0
2
0 266 -1 0
0 196 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p9 k-p0 k-p8 k-p1 s3 d-m1 d-p1
2
0 3
4 0
2
0 261 -1 0
0 198 0 1
1
end_operator
begin_operator
push k-p2 k-m2 k-p9 k-p1 k-p8 k-p2 s3 d-m1 d-p1
2
0 3
4 0
2
0 240 -1 0
0 197 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m1 k-m2 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 449 0 1
0 433 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m2 k-m2 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 444 0 1
0 417 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m3 k-m2 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 430 0 1
0 392 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m4 k-m2 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 405 0 1
0 363 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m5 k-m2 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 379 0 1
0 329 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m6 k-m2 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 346 0 1
0 288 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m7 k-m2 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 309 0 1
0 243 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-m8 k-m2 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 267 0 1
0 199 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p0 k-m2 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 454 0 1
0 445 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p1 k-m2 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 450 0 1
0 447 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p2 k-m2 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 435 0 1
0 436 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p3 k-m2 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 419 0 1
0 421 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p4 k-m2 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 393 0 1
0 406 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p5 k-m2 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 364 0 1
0 382 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p6 k-m2 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 332 0 1
0 348 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p7 k-m2 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 290 0 1
0 311 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p8 k-m2 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 245 0 1
0 271 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m1 k-p9 k-m2 k-p8 s5 d-m1 d-m1
2
0 5
3 0
2
0 177 0 1
0 221 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m1 k-m3 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 445 0 1
0 418 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m2 k-m3 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 433 0 1
0 397 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m3 k-m3 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 417 0 1
0 380 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m4 k-m3 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 392 0 1
0 347 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m5 k-m3 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 363 0 1
0 310 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m6 k-m3 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 329 0 1
0 268 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m7 k-m3 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 288 0 1
0 219 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-m8 k-m3 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 243 0 1
0 178 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p0 k-m3 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 447 0 1
0 432 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p1 k-m3 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 436 0 1
0 434 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p2 k-m3 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 421 0 1
0 420 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p3 k-m3 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 406 0 1
0 408 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p4 k-m3 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 382 0 1
0 394 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p5 k-m3 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 348 0 1
0 365 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p6 k-m3 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 311 0 1
0 333 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p7 k-m3 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 271 0 1
0 291 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m2 k-p8 k-m3 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 221 0 1
0 246 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m1 k-m4 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 432 0 1
0 396 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m2 k-m4 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 418 0 1
0 381 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m3 k-m4 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 397 0 1
0 352 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m4 k-m4 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 380 0 1
0 330 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m5 k-m4 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 347 0 1
0 289 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m6 k-m4 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 310 0 1
0 244 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-m7 k-m4 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 268 0 1
0 200 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p0 k-m4 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 434 0 1
0 409 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p1 k-m4 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 420 0 1
0 410 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p2 k-m4 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 408 0 1
0 407 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p3 k-m4 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 394 0 1
0 395 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p4 k-m4 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 365 0 1
0 368 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p5 k-m4 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 333 0 1
0 349 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p6 k-m4 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 291 0 1
0 312 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p7 k-m4 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 246 0 1
0 272 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m3 k-p8 k-m4 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 203 0 1
0 222 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m1 k-m5 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 409 0 1
0 366 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m2 k-m5 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 396 0 1
0 351 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m3 k-m5 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 381 0 1
0 331 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m4 k-m5 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 352 0 1
0 295 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m5 k-m5 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 330 0 1
0 269 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m6 k-m5 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 289 0 1
0 220 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-m7 k-m5 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 244 0 1
0 179 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p0 k-m5 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 410 0 1
0 383 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p1 k-m5 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 407 0 1
0 385 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p2 k-m5 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 395 0 1
0 384 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p3 k-m5 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 368 0 1
0 367 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p4 k-m5 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 349 0 1
0 350 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p5 k-m5 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 312 0 1
0 316 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p6 k-m5 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 272 0 1
0 292 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p7 k-m5 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 222 0 1
0 247 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m4 k-p8 k-m5 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 180 0 1
0 204 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m1 k-m6 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 383 0 1
0 334 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m2 k-m6 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 366 0 1
0 313 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m3 k-m6 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 351 0 1
0 294 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m4 k-m6 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 331 0 1
0 270 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m5 k-m6 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 295 0 1
0 226 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-m6 k-m6 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 269 0 1
0 201 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p0 k-m6 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 385 0 1
0 353 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p1 k-m6 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 384 0 1
0 355 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p2 k-m6 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 367 0 1
0 354 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p3 k-m6 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 350 0 1
0 335 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p4 k-m6 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 316 0 1
0 315 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p5 k-m6 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 292 0 1
0 293 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p6 k-m6 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 247 0 1
0 251 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m5 k-p7 k-m6 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 204 0 1
0 223 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-m1 k-m7 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 353 0 1
0 296 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-m2 k-m7 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 334 0 1
0 273 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-m3 k-m7 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 313 0 1
0 248 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-m4 k-m7 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 294 0 1
0 225 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-m5 k-m7 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 270 0 1
0 202 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p0 k-m7 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 355 0 1
0 314 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p1 k-m7 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 354 0 1
0 318 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p2 k-m7 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 335 0 1
0 317 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p3 k-m7 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 315 0 1
0 297 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p4 k-m7 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 293 0 1
0 275 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p5 k-m7 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 251 0 1
0 250 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p6 k-m7 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 223 0 1
0 224 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m6 k-p7 k-m7 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 182 0 1
0 184 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-m1 k-m8 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 314 0 1
0 249 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-m2 k-m8 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 296 0 1
0 227 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-m3 k-m8 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 273 0 1
0 205 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-m4 k-m8 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 248 0 1
0 181 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p0 k-m8 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 318 0 1
0 274 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p1 k-m8 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 317 0 1
0 277 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p2 k-m8 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 297 0 1
0 276 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p3 k-m8 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 275 0 1
0 252 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p4 k-m8 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 250 0 1
0 229 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p5 k-m8 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 224 0 1
0 207 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m7 k-p6 k-m8 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 184 0 1
0 183 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-m1 k-m9 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 274 0 1
0 206 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-m2 k-m9 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 249 0 1
0 185 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-p0 k-m9 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 277 0 1
0 228 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-p1 k-m9 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 276 0 1
0 231 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-p2 k-m9 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 252 0 1
0 230 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-p3 k-m9 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 229 0 1
0 208 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-m8 k-p4 k-m9 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 207 0 1
0 186 -1 0
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m1 k-m1 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 444 -1 0
0 452 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m2 k-m1 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 430 -1 0
0 446 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m3 k-m1 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 405 -1 0
0 431 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m4 k-m1 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 379 -1 0
0 414 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m5 k-m1 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 346 -1 0
0 388 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m6 k-m1 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 309 -1 0
0 358 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m7 k-m1 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 267 -1 0
0 323 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-m8 k-m1 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 218 -1 0
0 281 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p0 k-m1 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 449 -1 0
0 455 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p1 k-m1 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 454 -1 0
0 453 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p2 k-m1 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 450 -1 0
0 438 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p3 k-m1 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 435 -1 0
0 423 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p4 k-m1 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 419 -1 0
0 399 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p5 k-m1 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 393 -1 0
0 370 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p6 k-m1 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 364 -1 0
0 337 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p7 k-m1 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 332 -1 0
0 299 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p8 k-m1 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 290 -1 0
0 254 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p0 k-p9 k-m1 k-p8 s5 d-m1 d-m1
2
0 5
3 0
2
0 245 -1 0
0 188 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m1 k-p0 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 446 -1 0
0 448 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m2 k-p0 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 431 -1 0
0 441 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m3 k-p0 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 414 -1 0
0 428 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m4 k-p0 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 388 -1 0
0 413 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m5 k-p0 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 358 -1 0
0 387 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m6 k-p0 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 323 -1 0
0 357 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m7 k-p0 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 281 -1 0
0 322 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-m8 k-p0 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 233 -1 0
0 280 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p0 k-p0 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 452 -1 0
0 451 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p1 k-p0 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 455 -1 0
0 443 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p2 k-p0 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 453 -1 0
0 437 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p3 k-p0 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 438 -1 0
0 422 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p4 k-p0 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 423 -1 0
0 398 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p5 k-p0 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 399 -1 0
0 369 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p6 k-p0 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 370 -1 0
0 336 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p7 k-p0 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 337 -1 0
0 298 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p8 k-p0 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 299 -1 0
0 253 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p1 k-p9 k-p0 k-p8 s5 d-m1 d-m1
2
0 5
3 0
2
0 254 -1 0
0 187 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m1 k-p1 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 441 -1 0
0 440 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m2 k-p1 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 428 -1 0
0 429 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m3 k-p1 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 413 -1 0
0 416 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m4 k-p1 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 387 -1 0
0 400 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m5 k-p1 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 357 -1 0
0 373 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m6 k-p1 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 322 -1 0
0 339 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m7 k-p1 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 280 -1 0
0 301 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-m8 k-p1 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 232 -1 0
0 258 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p0 k-p1 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 448 -1 0
0 442 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p1 k-p1 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 451 -1 0
0 439 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p2 k-p1 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 443 -1 0
0 425 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p3 k-p1 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 437 -1 0
0 411 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p4 k-p1 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 422 -1 0
0 386 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p5 k-p1 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 398 -1 0
0 356 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p6 k-p1 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 369 -1 0
0 319 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p7 k-p1 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 336 -1 0
0 278 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p2 k-p8 k-p1 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 298 -1 0
0 234 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m1 k-p2 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 429 -1 0
0 426 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m2 k-p2 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 416 -1 0
0 415 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m3 k-p2 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 400 -1 0
0 401 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m4 k-p2 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 373 -1 0
0 376 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m5 k-p2 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 339 -1 0
0 359 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m6 k-p2 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 301 -1 0
0 324 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m7 k-p2 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 258 -1 0
0 282 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-m8 k-p2 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 209 -1 0
0 236 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p0 k-p2 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 440 -1 0
0 427 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p1 k-p2 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 442 -1 0
0 424 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p2 k-p2 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 439 -1 0
0 412 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p3 k-p2 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 425 -1 0
0 390 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p4 k-p2 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 411 -1 0
0 371 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p5 k-p2 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 386 -1 0
0 338 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p6 k-p2 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 356 -1 0
0 300 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p7 k-p2 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 319 -1 0
0 255 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p3 k-p8 k-p2 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 278 -1 0
0 210 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m1 k-p3 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 415 -1 0
0 403 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m2 k-p3 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 401 -1 0
0 391 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m3 k-p3 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 376 -1 0
0 375 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m4 k-p3 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 359 -1 0
0 360 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m5 k-p3 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 324 -1 0
0 327 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m6 k-p3 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 282 -1 0
0 302 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m7 k-p3 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 236 -1 0
0 259 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-m8 k-p3 k-m9 s5 d-m1 d-m1
2
0 5
3 0
2
0 189 -1 0
0 212 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p0 k-p3 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 426 -1 0
0 404 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p1 k-p3 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 427 -1 0
0 402 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p2 k-p3 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 424 -1 0
0 389 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p3 k-p3 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 412 -1 0
0 372 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p4 k-p3 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 390 -1 0
0 341 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p5 k-p3 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 371 -1 0
0 320 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p6 k-p3 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 338 -1 0
0 279 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p7 k-p3 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 300 -1 0
0 235 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p4 k-p8 k-p3 k-p7 s5 d-m1 d-m1
2
0 5
3 0
2
0 255 -1 0
0 190 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m1 k-p4 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 391 -1 0
0 377 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m2 k-p4 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 375 -1 0
0 362 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m3 k-p4 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 360 -1 0
0 343 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m4 k-p4 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 327 -1 0
0 326 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m5 k-p4 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 302 -1 0
0 303 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m6 k-p4 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 259 -1 0
0 263 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-m7 k-p4 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 212 -1 0
0 237 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p0 k-p4 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 403 -1 0
0 378 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p1 k-p4 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 404 -1 0
0 374 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p2 k-p4 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 402 -1 0
0 361 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p3 k-p4 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 389 -1 0
0 340 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p4 k-p4 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 372 -1 0
0 321 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p5 k-p4 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 341 -1 0
0 284 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p6 k-p4 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 320 -1 0
0 256 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p5 k-p7 k-p4 k-p6 s5 d-m1 d-m1
2
0 5
3 0
2
0 279 -1 0
0 211 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m1 k-p5 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 362 -1 0
0 344 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m2 k-p5 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 343 -1 0
0 328 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m3 k-p5 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 326 -1 0
0 306 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m4 k-p5 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 303 -1 0
0 286 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m5 k-p5 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 263 -1 0
0 262 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m6 k-p5 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 237 -1 0
0 238 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-m7 k-p5 k-m8 s5 d-m1 d-m1
2
0 5
3 0
2
0 191 -1 0
0 193 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p0 k-p5 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 377 -1 0
0 345 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p1 k-p5 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 378 -1 0
0 342 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p2 k-p5 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 374 -1 0
0 325 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p3 k-p5 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 361 -1 0
0 304 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p4 k-p5 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 340 -1 0
0 283 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p5 k-p5 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 321 -1 0
0 257 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p6 k-p6 k-p5 k-p5 s5 d-m1 d-m1
2
0 5
3 0
2
0 284 -1 0
0 214 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m1 k-p6 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 328 -1 0
0 307 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m2 k-p6 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 306 -1 0
0 287 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m3 k-p6 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 286 -1 0
0 264 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m4 k-p6 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 262 -1 0
0 241 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m5 k-p6 k-m6 s5 d-m1 d-m1
2
0 5
3 0
2
0 238 -1 0
0 216 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-m6 k-p6 k-m7 s5 d-m1 d-m1
2
0 5
3 0
2
0 193 -1 0
0 192 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p0 k-p6 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 344 -1 0
0 308 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p1 k-p6 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 345 -1 0
0 305 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p2 k-p6 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 342 -1 0
0 285 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p3 k-p6 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 325 -1 0
0 260 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p4 k-p6 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 304 -1 0
0 239 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p7 k-p5 k-p6 k-p4 s5 d-m1 d-m1
2
0 5
3 0
2
0 283 -1 0
0 213 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-m1 k-p7 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 287 -1 0
0 265 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-m2 k-p7 k-m3 s5 d-m1 d-m1
2
0 5
3 0
2
0 264 -1 0
0 242 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-m3 k-p7 k-m4 s5 d-m1 d-m1
2
0 5
3 0
2
0 241 -1 0
0 217 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-m4 k-p7 k-m5 s5 d-m1 d-m1
2
0 5
3 0
2
0 216 -1 0
0 195 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-p0 k-p7 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 307 -1 0
0 266 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-p1 k-p7 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 308 -1 0
0 261 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-p2 k-p7 k-p1 s5 d-m1 d-m1
2
0 5
3 0
2
0 305 -1 0
0 240 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-p3 k-p7 k-p2 s5 d-m1 d-m1
2
0 5
3 0
2
0 285 -1 0
0 215 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p8 k-p4 k-p7 k-p3 s5 d-m1 d-m1
2
0 5
3 0
2
0 260 -1 0
0 194 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p9 k-m1 k-p8 k-m2 s5 d-m1 d-m1
2
0 5
3 0
2
0 242 -1 0
0 196 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p9 k-p0 k-p8 k-m1 s5 d-m1 d-m1
2
0 5
3 0
2
0 265 -1 0
0 198 0 1
1
end_operator
begin_operator
push k-p2 k-p2 k-p9 k-p1 k-p8 k-p0 s5 d-m1 d-m1
2
0 5
3 0
2
0 266 -1 0
0 197 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m1 k-m2 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 449 0 1
0 445 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m2 k-m2 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 444 0 1
0 433 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m3 k-m2 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 430 0 1
0 417 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m4 k-m2 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 405 0 1
0 392 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m5 k-m2 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 379 0 1
0 363 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m6 k-m2 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 346 0 1
0 329 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m7 k-m2 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 309 0 1
0 288 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m8 k-m2 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 267 0 1
0 243 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-m9 k-m2 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 218 0 1
0 199 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p0 k-m2 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 454 0 1
0 447 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p1 k-m2 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 450 0 1
0 436 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p2 k-m2 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 435 0 1
0 421 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p3 k-m2 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 419 0 1
0 406 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p4 k-m2 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 393 0 1
0 382 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p5 k-m2 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 364 0 1
0 348 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p6 k-m2 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 332 0 1
0 311 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p7 k-m2 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 290 0 1
0 271 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m1 k-p8 k-m2 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 245 0 1
0 221 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m1 k-m3 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 445 0 1
0 432 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m2 k-m3 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 433 0 1
0 418 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m3 k-m3 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 417 0 1
0 397 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m4 k-m3 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 392 0 1
0 380 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m5 k-m3 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 363 0 1
0 347 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m6 k-m3 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 329 0 1
0 310 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m7 k-m3 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 288 0 1
0 268 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m8 k-m3 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 243 0 1
0 219 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-m9 k-m3 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 199 0 1
0 178 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p0 k-m3 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 447 0 1
0 434 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p1 k-m3 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 436 0 1
0 420 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p2 k-m3 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 421 0 1
0 408 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p3 k-m3 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 406 0 1
0 394 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p4 k-m3 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 382 0 1
0 365 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p5 k-m3 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 348 0 1
0 333 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p6 k-m3 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 311 0 1
0 291 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p7 k-m3 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 271 0 1
0 246 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m2 k-p8 k-m3 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 221 0 1
0 203 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m1 k-m4 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 432 0 1
0 409 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m2 k-m4 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 418 0 1
0 396 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m3 k-m4 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 397 0 1
0 381 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m4 k-m4 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 380 0 1
0 352 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m5 k-m4 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 347 0 1
0 330 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m6 k-m4 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 310 0 1
0 289 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m7 k-m4 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 268 0 1
0 244 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-m8 k-m4 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 219 0 1
0 200 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p0 k-m4 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 434 0 1
0 410 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p1 k-m4 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 420 0 1
0 407 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p2 k-m4 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 408 0 1
0 395 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p3 k-m4 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 394 0 1
0 368 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p4 k-m4 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 365 0 1
0 349 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p5 k-m4 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 333 0 1
0 312 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p6 k-m4 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 291 0 1
0 272 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p7 k-m4 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 246 0 1
0 222 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m3 k-p8 k-m4 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 203 0 1
0 180 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m1 k-m5 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 409 0 1
0 383 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m2 k-m5 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 396 0 1
0 366 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m3 k-m5 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 381 0 1
0 351 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m4 k-m5 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 352 0 1
0 331 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m5 k-m5 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 330 0 1
0 295 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m6 k-m5 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 289 0 1
0 269 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m7 k-m5 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 244 0 1
0 220 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-m8 k-m5 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 200 0 1
0 179 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p0 k-m5 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 410 0 1
0 385 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p1 k-m5 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 407 0 1
0 384 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p2 k-m5 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 395 0 1
0 367 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p3 k-m5 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 368 0 1
0 350 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p4 k-m5 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 349 0 1
0 316 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p5 k-m5 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 312 0 1
0 292 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p6 k-m5 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 272 0 1
0 247 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m4 k-p7 k-m5 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 222 0 1
0 204 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m1 k-m6 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 383 0 1
0 353 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m2 k-m6 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 366 0 1
0 334 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m3 k-m6 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 351 0 1
0 313 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m4 k-m6 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 331 0 1
0 294 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m5 k-m6 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 295 0 1
0 270 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m6 k-m6 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 269 0 1
0 226 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-m7 k-m6 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 220 0 1
0 201 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p0 k-m6 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 385 0 1
0 355 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p1 k-m6 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 384 0 1
0 354 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p2 k-m6 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 367 0 1
0 335 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p3 k-m6 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 350 0 1
0 315 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p4 k-m6 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 316 0 1
0 293 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p5 k-m6 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 292 0 1
0 251 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p6 k-m6 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 247 0 1
0 223 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m5 k-p7 k-m6 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 204 0 1
0 182 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m1 k-m7 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 353 0 1
0 314 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m2 k-m7 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 334 0 1
0 296 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m3 k-m7 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 313 0 1
0 273 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m4 k-m7 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 294 0 1
0 248 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m5 k-m7 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 270 0 1
0 225 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-m6 k-m7 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 226 0 1
0 202 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p0 k-m7 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 355 0 1
0 318 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p1 k-m7 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 354 0 1
0 317 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p2 k-m7 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 335 0 1
0 297 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p3 k-m7 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 315 0 1
0 275 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p4 k-m7 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 293 0 1
0 250 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p5 k-m7 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 251 0 1
0 224 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m6 k-p6 k-m7 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 223 0 1
0 184 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-m1 k-m8 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 314 0 1
0 274 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-m2 k-m8 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 296 0 1
0 249 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-m3 k-m8 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 273 0 1
0 227 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-m4 k-m8 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 248 0 1
0 205 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-m5 k-m8 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 225 0 1
0 181 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p0 k-m8 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 318 0 1
0 277 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p1 k-m8 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 317 0 1
0 276 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p2 k-m8 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 297 0 1
0 252 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p3 k-m8 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 275 0 1
0 229 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p4 k-m8 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 250 0 1
0 207 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m7 k-p5 k-m8 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 224 0 1
0 183 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-m1 k-m9 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 274 0 1
0 228 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-m2 k-m9 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 249 0 1
0 206 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-m3 k-m9 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 227 0 1
0 185 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-p0 k-m9 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 277 0 1
0 231 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-p1 k-m9 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 276 0 1
0 230 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-p2 k-m9 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 252 0 1
0 208 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-m8 k-p3 k-m9 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 229 0 1
0 186 -1 0
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m1 k-m1 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 449 -1 0
0 452 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m2 k-m1 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 444 -1 0
0 446 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m3 k-m1 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 430 -1 0
0 431 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m4 k-m1 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 405 -1 0
0 414 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m5 k-m1 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 379 -1 0
0 388 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m6 k-m1 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 346 -1 0
0 358 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m7 k-m1 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 309 -1 0
0 323 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m8 k-m1 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 267 -1 0
0 281 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-m9 k-m1 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 218 -1 0
0 233 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p0 k-m1 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 454 -1 0
0 455 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p1 k-m1 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 450 -1 0
0 453 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p2 k-m1 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 435 -1 0
0 438 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p3 k-m1 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 419 -1 0
0 423 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p4 k-m1 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 393 -1 0
0 399 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p5 k-m1 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 364 -1 0
0 370 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p6 k-m1 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 332 -1 0
0 337 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p7 k-m1 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 290 -1 0
0 299 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p8 k-m1 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 245 -1 0
0 254 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p0 k-p9 k-m1 k-p9 s4 d-m1 d-p0
2
0 4
7 0
2
0 177 -1 0
0 188 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m1 k-p0 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 452 -1 0
0 448 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m2 k-p0 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 446 -1 0
0 441 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m3 k-p0 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 431 -1 0
0 428 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m4 k-p0 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 414 -1 0
0 413 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m5 k-p0 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 388 -1 0
0 387 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m6 k-p0 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 358 -1 0
0 357 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m7 k-p0 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 323 -1 0
0 322 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m8 k-p0 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 281 -1 0
0 280 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-m9 k-p0 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 233 -1 0
0 232 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p0 k-p0 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 455 -1 0
0 451 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p1 k-p0 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 453 -1 0
0 443 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p2 k-p0 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 438 -1 0
0 437 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p3 k-p0 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 423 -1 0
0 422 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p4 k-p0 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 399 -1 0
0 398 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p5 k-p0 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 370 -1 0
0 369 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p6 k-p0 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 337 -1 0
0 336 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p7 k-p0 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 299 -1 0
0 298 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p8 k-p0 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 254 -1 0
0 253 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p1 k-p9 k-p0 k-p9 s4 d-m1 d-p0
2
0 4
7 0
2
0 188 -1 0
0 187 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m1 k-p1 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 448 -1 0
0 440 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m2 k-p1 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 441 -1 0
0 429 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m3 k-p1 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 428 -1 0
0 416 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m4 k-p1 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 413 -1 0
0 400 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m5 k-p1 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 387 -1 0
0 373 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m6 k-p1 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 357 -1 0
0 339 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m7 k-p1 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 322 -1 0
0 301 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m8 k-p1 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 280 -1 0
0 258 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-m9 k-p1 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 232 -1 0
0 209 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p0 k-p1 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 451 -1 0
0 442 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p1 k-p1 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 443 -1 0
0 439 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p2 k-p1 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 437 -1 0
0 425 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p3 k-p1 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 422 -1 0
0 411 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p4 k-p1 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 398 -1 0
0 386 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p5 k-p1 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 369 -1 0
0 356 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p6 k-p1 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 336 -1 0
0 319 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p7 k-p1 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 298 -1 0
0 278 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p2 k-p8 k-p1 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 253 -1 0
0 234 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m1 k-p2 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 440 -1 0
0 426 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m2 k-p2 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 429 -1 0
0 415 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m3 k-p2 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 416 -1 0
0 401 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m4 k-p2 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 400 -1 0
0 376 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m5 k-p2 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 373 -1 0
0 359 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m6 k-p2 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 339 -1 0
0 324 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m7 k-p2 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 301 -1 0
0 282 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m8 k-p2 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 258 -1 0
0 236 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-m9 k-p2 k-m9 s4 d-m1 d-p0
2
0 4
7 0
2
0 209 -1 0
0 189 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p0 k-p2 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 442 -1 0
0 427 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p1 k-p2 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 439 -1 0
0 424 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p2 k-p2 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 425 -1 0
0 412 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p3 k-p2 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 411 -1 0
0 390 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p4 k-p2 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 386 -1 0
0 371 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p5 k-p2 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 356 -1 0
0 338 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p6 k-p2 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 319 -1 0
0 300 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p7 k-p2 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 278 -1 0
0 255 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p3 k-p8 k-p2 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 234 -1 0
0 210 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m1 k-p3 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 426 -1 0
0 403 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m2 k-p3 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 415 -1 0
0 391 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m3 k-p3 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 401 -1 0
0 375 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m4 k-p3 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 376 -1 0
0 360 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m5 k-p3 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 359 -1 0
0 327 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m6 k-p3 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 324 -1 0
0 302 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m7 k-p3 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 282 -1 0
0 259 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-m8 k-p3 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 236 -1 0
0 212 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p0 k-p3 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 427 -1 0
0 404 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p1 k-p3 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 424 -1 0
0 402 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p2 k-p3 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 412 -1 0
0 389 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p3 k-p3 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 390 -1 0
0 372 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p4 k-p3 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 371 -1 0
0 341 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p5 k-p3 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 338 -1 0
0 320 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p6 k-p3 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 300 -1 0
0 279 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p7 k-p3 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 255 -1 0
0 235 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p4 k-p8 k-p3 k-p8 s4 d-m1 d-p0
2
0 4
7 0
2
0 210 -1 0
0 190 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m1 k-p4 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 403 -1 0
0 377 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m2 k-p4 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 391 -1 0
0 362 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m3 k-p4 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 375 -1 0
0 343 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m4 k-p4 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 360 -1 0
0 326 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m5 k-p4 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 327 -1 0
0 303 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m6 k-p4 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 302 -1 0
0 263 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m7 k-p4 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 259 -1 0
0 237 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-m8 k-p4 k-m8 s4 d-m1 d-p0
2
0 4
7 0
2
0 212 -1 0
0 191 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p0 k-p4 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 404 -1 0
0 378 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p1 k-p4 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 402 -1 0
0 374 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p2 k-p4 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 389 -1 0
0 361 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p3 k-p4 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 372 -1 0
0 340 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p4 k-p4 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 341 -1 0
0 321 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p5 k-p4 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 320 -1 0
0 284 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p6 k-p4 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 279 -1 0
0 256 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p5 k-p7 k-p4 k-p7 s4 d-m1 d-p0
2
0 4
7 0
2
0 235 -1 0
0 211 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m1 k-p5 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 377 -1 0
0 344 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m2 k-p5 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 362 -1 0
0 328 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m3 k-p5 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 343 -1 0
0 306 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m4 k-p5 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 326 -1 0
0 286 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m5 k-p5 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 303 -1 0
0 262 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m6 k-p5 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 263 -1 0
0 238 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-m7 k-p5 k-m7 s4 d-m1 d-p0
2
0 4
7 0
2
0 237 -1 0
0 193 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p0 k-p5 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 378 -1 0
0 345 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p1 k-p5 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 374 -1 0
0 342 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p2 k-p5 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 361 -1 0
0 325 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p3 k-p5 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 340 -1 0
0 304 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p4 k-p5 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 321 -1 0
0 283 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p5 k-p5 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 284 -1 0
0 257 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p6 k-p6 k-p5 k-p6 s4 d-m1 d-p0
2
0 4
7 0
2
0 256 -1 0
0 214 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m1 k-p6 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 344 -1 0
0 307 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m2 k-p6 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 328 -1 0
0 287 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m3 k-p6 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 306 -1 0
0 264 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m4 k-p6 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 286 -1 0
0 241 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m5 k-p6 k-m5 s4 d-m1 d-p0
2
0 4
7 0
2
0 262 -1 0
0 216 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-m6 k-p6 k-m6 s4 d-m1 d-p0
2
0 4
7 0
2
0 238 -1 0
0 192 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p0 k-p6 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 345 -1 0
0 308 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p1 k-p6 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 342 -1 0
0 305 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p2 k-p6 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 325 -1 0
0 285 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p3 k-p6 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 304 -1 0
0 260 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p4 k-p6 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 283 -1 0
0 239 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p7 k-p5 k-p6 k-p5 s4 d-m1 d-p0
2
0 4
7 0
2
0 257 -1 0
0 213 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-m1 k-p7 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 307 -1 0
0 265 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-m2 k-p7 k-m2 s4 d-m1 d-p0
2
0 4
7 0
2
0 287 -1 0
0 242 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-m3 k-p7 k-m3 s4 d-m1 d-p0
2
0 4
7 0
2
0 264 -1 0
0 217 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-m4 k-p7 k-m4 s4 d-m1 d-p0
2
0 4
7 0
2
0 241 -1 0
0 195 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-p0 k-p7 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 308 -1 0
0 266 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-p1 k-p7 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 305 -1 0
0 261 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-p2 k-p7 k-p2 s4 d-m1 d-p0
2
0 4
7 0
2
0 285 -1 0
0 240 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-p3 k-p7 k-p3 s4 d-m1 d-p0
2
0 4
7 0
2
0 260 -1 0
0 215 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p8 k-p4 k-p7 k-p4 s4 d-m1 d-p0
2
0 4
7 0
2
0 239 -1 0
0 194 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p9 k-m1 k-p8 k-m1 s4 d-m1 d-p0
2
0 4
7 0
2
0 265 -1 0
0 196 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p9 k-p0 k-p8 k-p0 s4 d-m1 d-p0
2
0 4
7 0
2
0 266 -1 0
0 198 0 1
1
end_operator
begin_operator
push k-p3 k-p0 k-p9 k-p1 k-p8 k-p1 s4 d-m1 d-p0
2
0 4
7 0
2
0 261 -1 0
0 197 0 1
1
end_operator
begin_operator
turn-down s0 s7
0
1
0 0 0 7
1
end_operator
begin_operator
turn-down s1 s0
0
1
0 0 1 0
1
end_operator
begin_operator
turn-down s2 s1
0
1
0 0 2 1
1
end_operator
begin_operator
turn-down s3 s2
0
1
0 0 3 2
1
end_operator
begin_operator
turn-down s4 s3
0
1
0 0 4 3
1
end_operator
begin_operator
turn-down s5 s4
0
1
0 0 5 4
1
end_operator
begin_operator
turn-down s6 s5
0
1
0 0 6 5
1
end_operator
begin_operator
turn-down s7 s6
0
1
0 0 7 6
1
end_operator
begin_operator
turn-up s0 s1
0
1
0 0 0 1
1
end_operator
begin_operator
turn-up s1 s2
0
1
0 0 1 2
1
end_operator
begin_operator
turn-up s2 s3
0
1
0 0 2 3
1
end_operator
begin_operator
turn-up s3 s4
0
1
0 0 3 4
1
end_operator
begin_operator
turn-up s4 s5
0
1
0 0 4 5
1
end_operator
begin_operator
turn-up s5 s6
0
1
0 0 5 6
1
end_operator
begin_operator
turn-up s6 s7
0
1
0 0 6 7
1
end_operator
begin_operator
turn-up s7 s0
0
1
0 0 7 0
1
end_operator
0
